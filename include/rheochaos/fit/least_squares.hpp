#pragma once
// Nonlinear least squares with lower bounds: minimise χ²(x) = Σᵢ fᵢ(x)² over x ≥ lower, where
// the fᵢ are weighted residuals (residual / standard deviation) with an analytic Jacobian.
//
// Unconstrained steps are GSL's multifit_nlinear (trust region, Levenberg–Marquardt, Moré
// parameter scaling; convergence by xtol on the step and gtol on the scaled gradient — GSL
// ignores ftol, so it is not offered). Bounds by an active set (the Lawson–Hanson scheme of
// NNLS, carried over to a nonlinear inner solver): the free parameters are fitted with the
// bound ones held at their bounds; a step that leaves the feasible region is cut back to the
// first bound it crosses, which then becomes active; an active bound is released when the
// gradient of χ² says χ² falls by moving into the feasible region (its Lagrange multiplier has
// the wrong sign). For a linear model (the flow curve is linear in a, b, c) this finds the
// constrained minimum; no parameter transformation distorts the covariance.
#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace rheochaos::fit {

// Row-major view of an n × p Jacobian, J(i, j) = ∂fᵢ/∂xⱼ.
class JacobianView {
 public:
  JacobianView(double* data, std::size_t rows, std::size_t cols) : data_(data), rows_(rows), cols_(cols) {}
  double& operator()(std::size_t i, std::size_t j) const { return data_[i * cols_ + j]; }
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] std::size_t cols() const { return cols_; }

 private:
  double* data_;
  std::size_t rows_, cols_;
};

struct LeastSquaresProblem {
  std::vector<std::string> parameter_names;  // one per parameter: their count is p
  std::size_t residuals = 0;                 // n
  // fᵢ(x) for all i. May throw (the exception reaches the caller of solve_least_squares).
  std::function<void(std::span<const double> x, std::span<double> f)> residual;
  // ∂fᵢ/∂xⱼ at x, all entries.
  std::function<void(std::span<const double> x, JacobianView jacobian)> jacobian;
  // Lower bound of each parameter (−∞: unbounded); empty: none bounded.
  std::vector<double> lower_bounds;
  // The last `penalties` of the residuals are one-sided penalties of inequality constraints
  // (zero where a constraint holds), not data: they steer the solver but count in neither χ²,
  // dof nor the covariance, and at least p residuals must be data.
  std::size_t penalties = 0;
};

struct LeastSquaresSettings {
  // GSL's tests: |dxᵢ| ≤ xtol (xtol + |xᵢ|) for every i, or
  // maxᵢ |gᵢ| max(xᵢ, 1) ≤ gtol max(½χ², 1) with g = Jᵀf.
  double xtol = 1e-10;
  double gtol = 1e-8;
  std::size_t max_iterations = 500;      // of each unconstrained solve
  std::size_t max_active_set_changes = 0;  // 0: 4 × parameters + 4
  // Below this ratio of the smallest to the largest singular value of the column-scaled
  // Jacobian at the solution the data do not determine every parameter (see LeastSquaresResult).
  double degeneracy_threshold = 1e-9;
};

struct LeastSquaresResult {
  std::vector<double> x;
  std::vector<bool> at_bound;     // held at its lower bound at the solution
  // Covariance (JᵀJ)⁻¹ of x from the full Jacobian at the solution (bound parameters
  // included, so the free parameters' errors are not understated by fixing the others),
  // row-major p × p, not scaled by χ²/dof.
  std::vector<double> covariance;
  std::vector<double> residuals;  // fᵢ at the solution (penalties included, last)
  std::vector<double> jacobian;   // row-major n × p at the solution
  double chi2 = 0.0;               // of the data residuals (penalties excluded)
  std::size_t dof = 0;            // n − penalties − p (bound parameters count as fitted)
  bool converged = false;
  std::string why;                // how the solver stopped, e.g. "small step (xtol)"
  std::size_t iterations = 0;     // GSL iterations, summed over active-set passes
  // Set if the Jacobian is (numerically) rank deficient: names the parameter that dominates
  // the singular direction, e.g. "b"; the covariance is then not meaningful (NaN).
  std::string undetermined;
};

// Throws std::invalid_argument for an ill-posed problem (n < p, sizes that disagree, a start
// below a bound or not finite) and whatever the callbacks throw. A residual or Jacobian that is
// not finite stops the solver with converged = false and `why` saying so.
[[nodiscard]] LeastSquaresResult solve_least_squares(const LeastSquaresProblem& problem, std::vector<double> start,
                                                     const LeastSquaresSettings& settings = {});

inline constexpr double unbounded = -std::numeric_limits<double>::infinity();

}  // namespace rheochaos::fit
