#include "rheochaos/reports/run_identity.hpp"

namespace rheochaos::reports {

nlohmann::json run_identity(const pde::Run& run) {
  return {{"phi", run.problem.phi},
          {"sigma", run.problem.drive.value},
          {"gamma", run.problem.model.Gamma},
          {"length", run.grid.length},
          {"points", run.grid.points}};
}

nlohmann::json with_run_identity(nlohmann::json report, const pde::Run& run) {
  report.update(run_identity(run));
  return report;
}

}  // namespace rheochaos::reports
