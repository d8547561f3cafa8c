// Uses the installed package: the model's characteristic packings, a growth rate, and a short
// PDE run, printed as "key value" lines that scripts/consumer_test.sh checks.
#include <cstdio>

#include "rheochaos/pde/integrator.hpp"
#include "rheochaos/stability/critical_points.hpp"
#include "rheochaos/stability/linear_stability.hpp"
#include "rheochaos/version.hpp"

int main() {
  using namespace rheochaos;
  const model::ModelParameters model;
  const auto packings = stability::characteristic_packings(model);
  const auto fc = model.flow_curve(0.7975);
  std::printf("version %s\n", build_info::version);
  std::printf("phi_c %.6f\n", packings.phi_c.value_or(-1.0));
  std::printf("k_c %.4f\n", stability::critical_wavenumber(fc, model.Gamma, 0.17));
  pde::Run run;
  run.grid.points = 41;
  run.output.t_end = 1.0;
  const auto summary = pde::integrate(run);
  std::printf("t_end %.3f\n", summary.t_reached);
  return 0;
}
