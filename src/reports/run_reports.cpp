#include "rheochaos/reports/run_reports.hpp"

#include <string>

#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const pde::Run& run, const recording::RecordedRun& result) {
  const auto& outcome = result.outcome;
  const auto& stats = outcome.statistics;
  const auto& totals = result.record.totals;
  return {{"t_end", outcome.t_reached},
          {"t_end_requested", run.output.t_end},
          {"stopped", outcome.status == pde::RunStatus::stopped},
          {"status", std::string(pde::to_string(outcome.status))},
          {"failure", outcome.status == pde::RunStatus::failed ? nlohmann::json(outcome.reason) : nlohmann::json(nullptr)},
          {"mean_gdot", number_or_null(stats.mean_gdot)},
          {"std_gdot", number_or_null(stats.std_gdot)},
          {"samples", stats.samples},
          {"steps", totals.steps},
          {"rhs_evals", totals.rhs_evals},
          {"jac_evals", totals.jac_evals},
          {"resumed_from", number_or_null(result.record.resumed_from)},
          {"phi", run.problem.phi},
          {"sigma", run.problem.drive.value},
          {"gamma", run.problem.model.Gamma},
          {"bc", std::string(model::to_string(run.problem.bc))},
          {"scheme", std::string(pde::to_string(run.grid.scheme))},
          {"integrator", std::string(pde::to_string(run.solver.integrator))},
          {"parameter_fingerprint", result.record.parameter_fingerprint}};
}

nlohmann::json run_parameters(const pde::Run& run) {
  return {{"phi", run.problem.phi},
          {"sigma", run.problem.drive.value},
          {"gamma", run.problem.model.Gamma},
          {"length", run.grid.length},
          {"points", run.grid.points}};
}

}  // namespace rheochaos::reports
