#pragma once
// Expressions of position in case files (initial velocity and pressure of a fluid block), e.g.
// "-cos(2*pi*x) * sin(2*pi*y)": the muparser library (Debian's libmuparser-dev) with the
// variables x, y, z (m), the constant pi and its functions (sin, cos, tan, exp, log, sqrt, abs,
// min, max, ... and the operators + - * / ^ and ?:).

#include <memory>
#include <string>

namespace seiche {

class SpaceExpression {
 public:
  // Throws std::invalid_argument with muparser's message (and the position in the text) when the
  // text is not an expression of x, y and z.
  explicit SpaceExpression(const std::string& text);
  double operator()(double x, double y, double z) const;
  const std::string& text() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // the parser holds the addresses of its variables
};

}  // namespace seiche
