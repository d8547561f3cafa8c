#include "rheochaos/fit/step_response.hpp"

#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::fit {
namespace {

class MeanRateRecorder final : public pde::Observer {
 public:
  explicit MeanRateRecorder(std::vector<double>& out) : out_(out) {}
  void on_output(const pde::Snapshot& s) override {
    if (s.t > 0.0) out_.push_back(s.mean_gdot);  // the initial state at t = 0 is reported first
  }

 private:
  std::vector<double>& out_;
};

}  // namespace

void StepExperiment::validate() const {
  if (run.problem.bc == model::BoundaryCondition::periodic_rate) {
    throw std::invalid_argument("a stress step needs a stress-driven boundary condition (walls, top or plate), not rate");
  }
  base::require_positive("sigma before the step", sigma_before);
  const auto fc = run.problem.model.flow_curve(run.problem.phi);
  if (!(fc.strain_rate(sigma_before) > 0.0)) {
    throw std::invalid_argument("sigma before the step = " + base::format_value(sigma_before) +
                                " has no flowing state at phi = " + base::format_value(run.problem.phi) +
                                " (gdot = " + base::format_value(fc.strain_rate(sigma_before)) + ")");
  }
  run.validate();
}

std::vector<double> step_response(const StepExperiment& experiment, double Gamma, const std::vector<double>& times) {
  if (times.empty()) throw std::invalid_argument("step response: no output times");
  pde::Run run = experiment.run;
  run.problem.model.Gamma = Gamma;
  run.output.t_start = 0.0;
  run.output.t_end = times.back();
  run.output.times = times;
  run.resume.reset();
  auto& initial = run.problem.initial;
  initial = {};
  initial.perturbation.kind = pde::PerturbationKind::none;
  initial.state = pde::InitialState::profile;
  const std::size_t nodes = pde::make_system(run).discretisation().nodes().size();
  const double b = run.problem.model.b;
  initial.sigma.assign(nodes, experiment.sigma_before);
  initial.w.assign(nodes, b * experiment.sigma_before);
  std::vector<double> mean_rate;
  mean_rate.reserve(times.size());
  MeanRateRecorder recorder(mean_rate);
  (void)pde::integrate(run, {&recorder});
  if (mean_rate.size() != times.size()) {
    throw std::runtime_error("step response: " + std::to_string(mean_rate.size()) + " outputs for " +
                             std::to_string(times.size()) + " times");
  }
  return mean_rate;
}

}  // namespace rheochaos::fit
