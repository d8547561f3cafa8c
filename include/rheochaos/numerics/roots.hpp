#pragma once
// Root finding and minimisation on GSL (polynomial solvers, Brent's methods). GSL types stay
// in the .cpp; a C++ exception thrown by the callback is carried across GSL and rethrown.
#include <functional>
#include <optional>
#include <vector>

namespace rheochaos::numerics {

using ScalarFunction = std::function<double(double)>;

struct Tolerance {
  double absolute = 1e-15;
  double relative = 1e-14;
  int max_iterations = 200;
};

// Real roots of x³ + a2 x² + a1 x + a0 in ascending order (GSL gsl_poly_solve_cubic; a double
// root is reported twice).
[[nodiscard]] std::vector<double> real_cubic_roots(double a2, double a1, double a0);

// Root of f in [lo, hi]; f(lo) and f(hi) must differ in sign (or one vanish), else throws.
[[nodiscard]] double find_root(const ScalarFunction& f, double lo, double hi, Tolerance tol = {});

// First root of f in [lo, hi] in increasing x: a uniform scan with `samples` points brackets
// the first sign change, Brent refines it. nullopt if no sign change is seen.
[[nodiscard]] std::optional<double> first_root(const ScalarFunction& f, double lo, double hi,
                                               int samples = 400, Tolerance tol = {});

// Location of the minimum of f on [lo, hi], given a guess with f(guess) < f(lo), f(hi).
[[nodiscard]] double find_minimum(const ScalarFunction& f, double lo, double guess, double hi,
                                  Tolerance tol = {});

}  // namespace rheochaos::numerics
