#include "rheochaos/pde/solver_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {
namespace {

using base::format_value;

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

std::string_view to_string(IntegratorKind k) { return k == IntegratorKind::ida ? "ida" : "cvode"; }

IntegratorKind parse_integrator(std::string_view name) {
  if (name == "cvode") return IntegratorKind::cvode;
  if (name == "ida") return IntegratorKind::ida;
  bad("integrator '" + std::string(name) + "' is not one of cvode, ida");
}

std::string_view to_string(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::automatic: return "auto";
    case LinearSolverKind::band: return "band";
    case LinearSolverKind::dense: return "dense";
    case LinearSolverKind::gmres: return "gmres";
  }
  return "auto";
}

LinearSolverKind parse_linear_solver(std::string_view name) {
  for (auto k : {LinearSolverKind::automatic, LinearSolverKind::band, LinearSolverKind::dense, LinearSolverKind::gmres})
    if (name == to_string(k)) return k;
  bad("linear solver '" + std::string(name) + "' is not one of auto, band, dense, gmres");
}

void SolverSettings::validate() const {
  if (!std::isfinite(rtol) || rtol < 1e-13 || rtol > 0.1) bad("rtol = " + format_value(rtol) + " is outside [1e-13, 0.1]");
  if (!std::isfinite(atol) || atol <= 0 || atol > 1) bad("atol = " + format_value(atol) + " is outside (0, 1]");
  base::require_non_negative("max step", max_step);
  base::require_positive("divergence limit", divergence_limit);
  base::require_non_negative("initial step", initial_step);
  if (max_order < 1 || max_order > 5) bad("max order = " + std::to_string(max_order) + " is outside 1..5");
  if (max_steps < 1) bad("max steps = " + std::to_string(max_steps) + " must be >= 1");
  if (krylov_dimension < 1) bad("krylov dimension = " + std::to_string(krylov_dimension) + " must be >= 1");
  base::require_positive("krylov tolerance factor", krylov_tolerance_factor);
}

}  // namespace rheochaos::pde
