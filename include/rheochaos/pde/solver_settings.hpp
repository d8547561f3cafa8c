#pragma once
// How the semi-discrete system is advanced in time: integrator, tolerances, step limits and the
// Newton iterations' linear solver (the "solver" of a run, apart from its problem, grid and
// output schedule). SUNDIALS types never appear here.
#include <string_view>

#include "rheochaos/ode/settings.hpp"

namespace rheochaos::pde {

enum class IntegratorKind { cvode, ida };
[[nodiscard]] std::string_view to_string(IntegratorKind);
// "cvode" | "ida"; throws std::invalid_argument naming the text otherwise.
[[nodiscard]] IntegratorKind parse_integrator(std::string_view name);

// The linear solver of the Newton iterations.
enum class LinearSolverKind {
  automatic,  // band for fd2/fd4, dense for spectral
  band,       // banded LU of the analytic Jacobian (fd2, fd4; periodic grids reordered to a band)
  dense,      // dense LU of the analytic Jacobian (small systems)
  gmres,      // matrix-free GMRES on the analytic J·v, preconditioned by the banded fd2 Jacobian
              // of the same nodes (uniform grids: fd2, fd4, periodic spectral)
};
[[nodiscard]] std::string_view to_string(LinearSolverKind);
// "auto" | "band" | "dense" | "gmres"; throws std::invalid_argument naming the text otherwise.
[[nodiscard]] LinearSolverKind parse_linear_solver(std::string_view name);

struct SolverSettings {
  IntegratorKind integrator = IntegratorKind::cvode;
  double rtol = 1e-6;  // relative tolerance, in [1e-13, 1e-1]
  double atol = 1e-9;  // absolute tolerance on every unknown, in (0, 1]
  double max_step = 0.0;       // 0: unlimited; else > 0
  int max_order = 5;           // BDF order limit, 1…5
  long max_steps = 1'000'000;  // internal steps allowed between two output times
  double initial_step = 0.0;   // 0: the solver's estimate
  // A run whose |σ|, |w| or |γ̇| exceeds this anywhere (model units, where the stationary
  // states are O(1)) is diverging — e.g. the literal relaxation rate anti-relaxing where γ̇ < 0
  // — and fails (RunStatus::failed, FailureKind::diverged) with the last output state, instead
  // of reporting numbers that are meaningless.
  double divergence_limit = 1e6;
  // Vector and direct-solver layer under CVODE/IDA (ode/settings.hpp): optimised, or SUNDIALS'
  // own (the unoptimised reference the optimised layer is checked against).
  ode::Kernels kernels = ode::Kernels::optimised;
  LinearSolverKind linear_solver = LinearSolverKind::automatic;
  int krylov_dimension = 10;              // gmres: Krylov subspace size, ≥ 1
  double krylov_tolerance_factor = 0.05;  // gmres: linear tolerance / nonlinear tolerance, > 0

  // Throws std::invalid_argument with a one-line message naming the offending value. (Whether
  // the linear solver suits the scheme and grid is checked by Run::validate.)
  void validate() const;
};

}  // namespace rheochaos::pde
