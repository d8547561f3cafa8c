#include "rheochaos/pde/problem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"
#include "rheochaos/pde/semi_discrete_system.hpp"

namespace rheochaos::pde {
namespace {

using base::format_value;
using model::BoundaryCondition;
constexpr double pi = std::numbers::pi;

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

// Stationary stress under rate control: γ̇(σ) = rate, the root nearest the hint.
double stationary_stress_for_rate(const model::FlowCurve& fc, double rate, double hint) {
  // Scanned in s = σ^½, where γ̇ is a polynomial whose c s⁴ term dominates for large s.
  const auto g = [&](double s) { return fc.strain_rate(s * s) - rate; };
  double s_max = std::max({2.0 * std::sqrt(hint), std::pow((rate + 1.0) / fc.c, 0.25), 1.0});
  while (g(s_max) <= 0) s_max *= 2;
  const int samples = 4000;
  std::vector<double> roots;
  double x0 = 0.0, g0 = g(0.0);
  for (int i = 1; i <= samples; ++i) {
    const double x1 = s_max * i / samples, g1 = g(x1);
    if (g0 == 0.0) roots.push_back(x0);
    else if (g0 * g1 < 0) roots.push_back(numerics::find_root(g, x0, x1));
    x0 = x1;
    g0 = g1;
  }
  if (roots.empty()) bad("no stationary flow with mean strain rate " + format_value(rate));
  double best = roots.front() * roots.front();
  for (double s : roots)
    if (std::fabs(s * s - hint) < std::fabs(best - hint)) best = s * s;
  return best;
}

double mode_shape(BoundaryCondition bc, int m, double y, double L) {
  switch (bc) {
    case BoundaryCondition::stress_both_walls: return std::sin(m * pi * y / L);
    case BoundaryCondition::stress_top:
    case BoundaryCondition::massive_plate: return std::cos((m - 0.5) * pi * y / L);
    case BoundaryCondition::periodic_rate: return std::cos(2 * pi * m * y / L);
  }
  return 0.0;
}

}  // namespace

void Problem::validate() const {
  model.validate();
  base::require_finite("phi", phi);
  const model::FlowCurve fc = model.flow_curve(phi);  // throws if φ is outside the law
  if (!(fc.a > 0)) {
    bad("phi = " + format_value(phi) + " gives a(phi) = " + format_value(fc.a) +
        ": the mass factor a + 4c|s|^3 vanishes at sigma = 0 (need a > 0, phi < phi_eta)");
  }
  drive.validate("sigma0");
  if (bc == BoundaryCondition::periodic_rate) {
    base::require_positive("rate", rate);
    if (!drive.is_constant()) {
      bad("a " + std::string(base::to_string(drive.kind)) +
          " drive of the stress contradicts the imposed mean strain rate (bc rate keeps the rate, not the stress)");
    }
    base::require_positive("sigma0 (initial stress hint)", drive.value);
    if (initial.state == InitialState::jammed) {
      bad("a jammed initial state (gdot = 0) contradicts the imposed mean strain rate " + format_value(rate));
    }
  } else {
    base::require_positive("sigma0", drive.value);
  }
  if (bc == BoundaryCondition::massive_plate) base::require_positive("plate mass M", plate_mass);
  const Perturbation& p = initial.perturbation;
  if (p.kind != PerturbationKind::none) base::require_non_negative("perturbation amplitude", p.amplitude);
  if (p.kind == PerturbationKind::mode && p.mode < 1) {
    bad("perturbation mode = " + std::to_string(p.mode) + " must be >= 1");
  }
  if (p.w_ratio) base::require_finite("perturbation w ratio", *p.w_ratio);
}

void Problem::validate_over(double t_start, double t_end) const {
  validate();
  if (bc == BoundaryCondition::periodic_rate) return;
  const double lowest = drive.minimum(t_start, t_end);
  if (!(lowest > 0)) {
    bad("sigma0 = " + drive.description() + " reaches " + format_value(lowest) + " <= 0 between t = " +
        format_value(t_start) + " and " + format_value(t_end) + " (the imposed stress must stay > 0)");
  }
  if (initial.state == InitialState::stationary_flow) {
    const double s0 = drive.at(t_start);
    const double g = model.flow_curve(phi).strain_rate(s0);
    if (!(g > 0)) {
      bad("no flowing state at sigma0 = " + format_value(s0) + ": gdot(sigma0) = " + format_value(g) +
          " <= 0 (use the jammed initial state)");
    }
  }
}

PerturbationKind parse_perturbation_kind(std::string_view name) {
  for (const auto kind : {PerturbationKind::none, PerturbationKind::random, PerturbationKind::mode}) {
    if (name == to_string(kind)) return kind;
  }
  throw std::invalid_argument("perturbation '" + std::string(name) + "' is none of none, random, mode");
}

std::string_view to_string(PerturbationKind kind) {
  switch (kind) {
    case PerturbationKind::none: return "none";
    case PerturbationKind::random: return "random";
    case PerturbationKind::mode: return "mode";
  }
  return "?";
}

std::vector<double> initial_state(const Problem& problem, const SemiDiscreteSystem& system, double t_start) {
  const Discretisation& g = system.discretisation();
  const model::FlowCurve& fc = system.flow_curve();
  const int nodes = g.node_count();
  const double sigma0 = problem.drive.at(t_start);
  std::vector<double> sigma(nodes), w(nodes);
  switch (problem.initial.state) {
    case InitialState::stationary_flow: {
      double s0 = sigma0;
      if (problem.bc == BoundaryCondition::periodic_rate) s0 = stationary_stress_for_rate(fc, problem.rate, sigma0);
      if (!(fc.strain_rate(s0) > 0)) {
        bad("no flowing state at sigma0 = " + format_value(s0) + ": gdot = " + format_value(fc.strain_rate(s0)) +
            " <= 0");
      }
      std::fill(sigma.begin(), sigma.end(), s0);
      std::fill(w.begin(), w.end(), fc.b * s0);
      break;
    }
    case InitialState::jammed:
      std::fill(sigma.begin(), sigma.end(), sigma0);
      std::fill(w.begin(), w.end(), fc.frictionless_strain_rate(sigma0));
      break;
    case InitialState::profile:
      if (static_cast<int>(problem.initial.sigma.size()) != nodes ||
          static_cast<int>(problem.initial.w.size()) != nodes) {
        bad("initial profile has " + std::to_string(problem.initial.sigma.size()) + " sigma and " +
            std::to_string(problem.initial.w.size()) + " w values, the grid has " + std::to_string(nodes) +
            " nodes");
      }
      sigma = problem.initial.sigma;
      w = problem.initial.w;
      break;
  }
  const Perturbation& p = problem.initial.perturbation;
  if (p.kind != PerturbationKind::none && p.amplitude > 0) {
    std::mt19937_64 engine(p.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int j = 0; j < nodes; ++j) {
      double d = 0.0;
      if (p.kind == PerturbationKind::random) {
        if (g.kind(j) != NodeKind::unknown) continue;
        d = p.amplitude * normal(engine);
      } else {
        d = p.amplitude * mode_shape(problem.bc, p.mode, g.nodes()[j], g.length());
      }
      if (g.kind(j) == NodeKind::unknown) sigma[j] += d;
      if (p.w_ratio) w[j] += *p.w_ratio * d;
    }
  }
  std::vector<double> u = system.pack(sigma, w, 0.0);
  if (system.plate_index() >= 0) {
    const bool given = problem.initial.state == InitialState::profile && std::isfinite(problem.initial.plate_velocity);
    u[system.plate_index()] = given ? problem.initial.plate_velocity : system.integrated_strain_rate(t_start, u);
  }
  return u;
}

}  // namespace rheochaos::pde
