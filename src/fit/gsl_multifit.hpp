#pragma once
// RAII around GSL's multifit_nlinear trust-region solver for one unconstrained problem of n
// residuals in p parameters. Private to the fit module: no GSL type leaves it.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "rheochaos/fit/least_squares.hpp"

namespace rheochaos::fit::detail {

struct UnconstrainedProblem {
  std::size_t residuals = 0;
  std::size_t parameters = 0;
  std::function<void(std::span<const double> x, std::span<double> f)> residual;
  std::function<void(std::span<const double> x, JacobianView jacobian)> jacobian;
};

struct SolveOutcome {
  bool converged = false;
  std::string why;
  std::size_t iterations = 0;
};

class GslMultifit {
 public:
  GslMultifit(std::size_t residuals, std::size_t parameters);
  ~GslMultifit();
  GslMultifit(const GslMultifit&) = delete;
  GslMultifit& operator=(const GslMultifit&) = delete;

  // Iterates from x (overwritten with the last accepted point) until xtol or gtol holds, the
  // iteration limit or no further progress. Exceptions of the callbacks are rethrown here.
  SolveOutcome solve(const UnconstrainedProblem& problem, std::span<double> x, const LeastSquaresSettings& settings);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace rheochaos::fit::detail
