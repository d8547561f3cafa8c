#include "rheochaos/fit/stress_run.hpp"

#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/pde/integrator.hpp"

namespace rheochaos::fit {
namespace {

class MeanRateRecorder final : public pde::Observer {
 public:
  MeanRateRecorder(std::vector<double>& out, double from) : out_(out), from_(from) {}
  void on_output(const pde::Snapshot& s) override {
    if (s.t >= from_) out_.push_back(s.mean_gdot);  // the initial state at t = 0 is reported first
  }

 private:
  std::vector<double>& out_;
  double from_;
};

}  // namespace

void StressRunExperiment::validate() const {
  if (run.problem.bc == model::BoundaryCondition::periodic_rate) {
    throw std::invalid_argument("a stress-controlled run needs a stress-driven boundary condition (walls, top or plate), not rate");
  }
  base::require_positive("transient", transient);
  if (run.problem.initial.state != pde::InitialState::stationary_flow) {
    throw std::invalid_argument("a stress-controlled run for the statistics fit starts from stationary flow (with its perturbation)");
  }
  run.validate();
}

std::vector<double> stress_run_rate(const StressRunExperiment& experiment, double Gamma, double dt, std::size_t samples) {
  base::require_positive("sample interval", dt);
  if (samples == 0) throw std::invalid_argument("stress run: no samples requested");
  pde::Run run = experiment.run;
  run.problem.model.Gamma = Gamma;
  run.output.t_start = 0.0;
  run.output.times.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) run.output.times[i] = experiment.transient + dt * static_cast<double>(i);
  run.output.t_end = run.output.times.back();
  run.resume.reset();
  std::vector<double> rate;
  rate.reserve(samples);
  MeanRateRecorder recorder(rate, 0.5 * experiment.transient);
  (void)pde::integrate(run, {&recorder});
  if (rate.size() != samples) {
    throw std::runtime_error("stress run: " + std::to_string(rate.size()) + " outputs for " + std::to_string(samples) + " times");
  }
  return rate;
}

}  // namespace rheochaos::fit
