#pragma once
// Eigen's headers as Seiche uses them: dense (small systems, rotations) and sparse with its
// iterative solvers (the ISPH pressure equation). GCC 12 reports Eigen's AVX-512 packet code as
// maybe-uninitialized: a known false positive of Eigen with -march=native, silenced here alone.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <unsupported/Eigen/IterativeSolvers>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
