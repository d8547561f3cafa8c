#include "rheochaos/dem/run_settings.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::dem {
namespace {

using base::format_value;

void require_blocks(int blocks) {
  if (blocks < 2) throw std::invalid_argument("blocks = " + std::to_string(blocks) + " must be >= 2");
}

void require_control_every(std::uint64_t steps) {
  if (steps < 1) throw std::invalid_argument("control every = 0 steps: the feedback needs >= 1");
}

void require_rate(std::string_view name, double rate) {
  base::require_finite(name, rate);
  if (rate == 0.0) throw std::invalid_argument(std::string(name) + " must be non-zero");
}

void require_transient(double transient, double strain) {
  base::require_positive("strain", strain);
  base::require_non_negative("transient strain", transient);
  if (!(transient < strain)) {
    throw std::invalid_argument("transient strain " + format_value(transient) + " must be below the strain " +
                                format_value(strain));
  }
}

}  // namespace

void SystemSettings::validate() const {
  contact.validate();
  if (configuration) {
    if (configuration->particles.size() == 0) throw std::invalid_argument("the configuration has no disks");
    return;
  }
  if (packing.particles < 2) {
    throw std::invalid_argument("particles = " + std::to_string(packing.particles) + " must be >= 2");
  }
  base::require_positive("phi", packing.phi);
  base::require_positive("packing skin", packing.skin);
}

Packing SystemSettings::periodic_packing() const {
  validate();
  return configuration ? *configuration : prepare_packing(packing);
}

void NumericsSettings::validate() const {
  base::require_positive("dt", dt);
  base::require_positive("skin", skin);
  if (threads < 0) throw std::invalid_argument("threads = " + std::to_string(threads) + " must be >= 0");
}

SimulationSettings simulation_settings(const SystemSettings& system, const NumericsSettings& numerics) {
  SimulationSettings s;
  s.contact = system.contact;
  s.dt = numerics.dt;
  s.skin = numerics.skin;
  s.threads = numerics.threads;
  return s;
}

std::optional<std::string> time_step_warning(const Particles& particles, const SimulationSettings& settings) {
  const double tc = shortest_contact_time(particles, settings.contact);
  if (settings.dt <= tc / 30.0) return std::nullopt;
  char steps[32];
  std::snprintf(steps, sizeof steps, "%.1f", tc / settings.dt);
  return "dt = " + format_value(settings.dt) + " resolves the contact time t_c = " + format_value(tc) +
         " with only " + steps + " steps";
}

void OutputSchedule::validate() const {
  if (sample_every == 0) throw std::invalid_argument("sample interval must be >= 1 step");
  base::require_non_negative("fields interval", fields_every);
  base::require_non_negative("checkpoint interval", checkpoint_every);
}

void ShearProtocol::validate() const {
  require_rate("shear rate", rate);
  require_transient(transient_strain, strain);
  require_blocks(blocks);
}

void WallsProtocol::validate() const {
  sigma.validate("sigma");
  base::require_positive("t_end", t_end);
  base::require_positive("wall layer thickness", layer);
  base::require_non_negative("wall mass", wall_mass);
  require_blocks(blocks);
}

void FeedbackProtocol::validate() const {
  sigma.validate("sigma");
  base::require_positive("t_end", t_end);
  base::require_positive("feedback time", feedback_time);
  require_control_every(control_every);
  base::require_finite("initial rate", initial_rate);
  require_blocks(blocks);
}

void RateScan::validate() const {
  if (rates.empty()) throw std::invalid_argument("a rate scan needs at least one rate");
  for (double r : rates) require_rate("rate " + format_value(r), r);
  require_transient(transient_strain, strain);
  require_blocks(blocks);
}

ShearProtocol RateScan::point(std::size_t k) const {
  ShearProtocol p;
  p.rate = rates.at(k);
  p.strain = strain;
  p.transient_strain = transient_strain;
  p.blocks = blocks;
  return p;
}

void StressScan::validate() const {
  if (sigmas.empty()) throw std::invalid_argument("a stress scan needs at least one stress");
  for (double s : sigmas) base::require_positive("sigma", s);
  base::require_positive("time per point", time_per_point);
  base::require_positive("feedback time", feedback_time);
  require_control_every(control_every);
  base::require_finite("initial rate", initial_rate);
  require_blocks(blocks);
}

FeedbackProtocol StressScan::point(std::size_t k) const {
  FeedbackProtocol p;
  p.sigma = base::Drive::constant(sigmas.at(k));
  p.t_end = time_per_point;
  p.feedback_time = feedback_time;
  p.control_every = control_every;
  p.initial_rate = initial_rate;
  p.blocks = blocks;
  return p;
}

}  // namespace rheochaos::dem
