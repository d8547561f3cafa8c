#include "rheochaos/sweep/settings.hpp"

#include <sstream>
#include <stdexcept>

#include "rheochaos/base/hash.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::sweep {
namespace {

void set(pde::Run& run, Parameter parameter, double value) {
  switch (parameter) {
    case Parameter::phi: run.problem.phi = value; break;
    case Parameter::sigma: run.problem.drive = base::Drive::constant(value); break;
    case Parameter::gamma: run.problem.model.Gamma = value; break;
    case Parameter::length: run.grid.length = value; break;
  }
}

std::string point_text(const Grid& grid, const Task& task) {
  std::string text = std::string(to_string(grid.x.parameter)) + " = " + base::format_value(task.x);
  if (grid.y) text += ", " + std::string(to_string(grid.y->parameter)) + " = " + base::format_value(task.y);
  return text;
}

}  // namespace

pde::Run Settings::task_run(const Task& task) const {
  pde::Run run = base;
  set(run, grid.x.parameter, task.x);
  if (grid.y) set(run, grid.y->parameter, task.y);
  run.problem.initial.perturbation.seed = base.problem.initial.perturbation.seed + static_cast<std::uint64_t>(task.seed);
  auto& initial = run.problem.initial.state;
  if (start == Start::jammed) {
    initial = pde::InitialState::jammed;
  } else if (run.problem.bc == model::BoundaryCondition::periodic_rate) {
    initial = pde::InitialState::stationary_flow;
  } else {
    // Validate first, so that φ outside the law's domain is reported as such.
    run.problem.model.validate();
    const double sigma0 = run.problem.drive.value;
    const bool flows = sigma0 > 0 && run.problem.model.flow_curve(run.problem.phi).strain_rate(sigma0) > 0;
    initial = flows ? pde::InitialState::stationary_flow : pde::InitialState::jammed;
  }
  return run;
}

void Settings::validate() const {
  grid.validate();
  classification.classification.validate();
  base::require_non_negative("sample interval", classification.sample_interval);
  for (std::size_t point = 0; point < grid.points(); ++point) {
    const Task task = grid.task(point * static_cast<std::size_t>(grid.seeds));
    try {
      const pde::Run run = task_run(task);
      run.validate();
      if (run.problem.initial.state == pde::InitialState::profile) {
        throw std::invalid_argument("a profile initial state cannot be swept");
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("sweep point " + point_text(grid, task) + ": " + e.what());
    }
  }
}

std::string Settings::description() const {
  pde::Run run = base;  // the swept parameters' base values do not count
  set(run, grid.x.parameter, 1.0);
  if (grid.y) set(run, grid.y->parameter, 1.0);
  const auto& p = run.problem.initial.perturbation;
  const auto& s = run.solver;
  const auto& l = classification.lyapunov;
  const auto& c = classification.classification;
  std::ostringstream out;
  out.precision(17);
  out << pde::state_description(run) << "; grid " << grid.text()
      << "; start " << (start == Start::jammed ? "jammed" : "flow where possible") << "; perturbation "
      << static_cast<int>(p.kind) << " amplitude=" << p.amplitude << " seed=" << p.seed << " mode=" << p.mode
      << " w_ratio=" << (p.w_ratio ? *p.w_ratio : -1.0) << "; t_start=" << run.output.t_start
      << "; solver " << static_cast<int>(s.integrator) << " rtol=" << s.rtol << " atol=" << s.atol
      << " max_step=" << s.max_step << " max_order=" << s.max_order << " max_steps=" << s.max_steps
      << " initial_step=" << s.initial_step << " divergence_limit=" << s.divergence_limit
      << " kernels=" << static_cast<int>(s.kernels) << "; lyapunov exponents=" << l.exponents
      << " transient=" << l.transient << " max_time=" << l.max_time << " min_time=" << l.min_time
      << " rel=" << l.relative_tolerance << " abs=" << l.absolute_tolerance << " blocks=" << l.blocks
      << " min_intervals=" << l.min_intervals_per_block << " qr=" << l.qr_interval << " qr_range=" << l.min_qr_interval
      << ".." << l.max_qr_interval << " growth=" << l.max_growth << " seed=" << l.seed
      << "; sample_interval=" << classification.sample_interval << "; classification jammed_rate=" << c.jammed_rate
      << " tail=" << c.tail_fraction << " stationary=" << c.stationary_tolerance << " period=" << c.period_tolerance
      << " multiplicity=" << c.max_multiplicity << " significance=" << c.lambda_significance
      << " lambda_zero=" << c.lambda_zero << " K=" << c.chaos_K << " samples_per_period=" << c.samples_per_period
      << " min_01=" << c.min_zero_one_samples << " 01 frequencies=" << c.zero_one.frequencies
      << " cut=" << c.zero_one.cut_fraction << " seed=" << c.zero_one.seed;
  return out.str();
}

std::string Settings::fingerprint() const {
  base::Fnv1a hash;
  hash.add(description());
  return hash.hex();
}

}  // namespace rheochaos::sweep
