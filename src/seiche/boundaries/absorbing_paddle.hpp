#pragma once
// Active absorption at a piston paddle (geometry[].motion.absorption = true): the paddle adds to
// its stroke the motion that absorbs the waves coming back to it, so that reflections from a
// structure or the far end do not build up between the paddle and them. The shallow-water form
// of Schaffer & Klopman (2000, "Review of multidirectional active wave absorption methods",
// J. Waterway Port Coastal Ocean Eng. 126(2)), as in DualSPHysics' AWAS (Altomare et al. 2017,
// Coast. Eng. 127): the correction velocity is u_c = -sqrt(g / h) (eta_m - eta_t), eta_m the level a
// gauge just in front of the paddle measures, eta_t the one the paddle's theory expects there;
// the correction's displacement x_c drifts back to zero over `drift` seconds (-x_c / drift is
// added), so that a paddle does not wander off its stroke. u_c is set before each step from the
// state at its start and held over the step.

#include <cmath>

#include "seiche/boundaries/motion.hpp"

namespace seiche {

// The correction velocity of an absorbing paddle: eta_measured the gauge's level above the still
// water at time t, x_c the correction's displacement so far, g the gravity's magnitude.
template <int D>
double absorbing_velocity(const Motion<D>& m, double eta_measured, double t, double x_c, double g) {
  const double drift = 20 * (m.s.period > 0 ? m.s.period : m.s.peak_period);
  if (!std::isfinite(eta_measured)) eta_measured = m.target_level(t);  // a dry gauge: no correction
  return -std::sqrt(g / m.s.water_depth) * (eta_measured - m.target_level(t)) - x_c / drift;
}

}  // namespace seiche
