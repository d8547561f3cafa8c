#include "rheochaos/recording/dem_summary.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/recording/flow_curve_file.hpp"

namespace rheochaos::recording {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool is_scan(dem::Protocol p) { return p == dem::Protocol::rate_scan || p == dem::Protocol::stress_scan; }

void put_average(DemSummary::Fields& f, const std::string& name, const base::BlockAverage& a, const std::string& error) {
  f.emplace_back(name, a.mean);
  f.emplace_back(error, a.error);
  if (a.why) f.emplace_back(error + "_why", *a.why);
}

}  // namespace

DemSummary::Fields steady_state_fields(const dem::SteadyState& s, bool as_point) {
  DemSummary::Fields f;
  put_average(f, as_point ? "rate" : "mean_gdot", s.gamma_dot, as_point ? "rate_err" : "gdot_err");
  f.emplace_back("std_gdot", s.gamma_dot_std);
  put_average(f, "sigma_xy", s.sigma_xy, "sigma_err");
  put_average(f, "pressure", s.pressure, "pressure_err");
  f.emplace_back("sigma_imposed", s.sigma_imposed);
  f.emplace_back("sigma_xy_contact", s.sigma_xy_contact);
  f.emplace_back("coordination", s.coordination);
  f.emplace_back("sliding_fraction", s.sliding_fraction);
  f.emplace_back("samples", static_cast<std::int64_t>(s.samples));
  f.emplace_back("steps", static_cast<std::int64_t>(s.steps));
  f.emplace_back("wall_seconds", s.wall_seconds);
  f.emplace_back("particle_steps_per_s", s.particle_steps_per_s);
  return f;
}

DemSummary summarize(const dem::RunOutcome& outcome, const SummaryContext& context) {
  DemSummary s;
  const auto& state = outcome.state;
  const auto& sim = state.simulation;
  const bool scan = is_scan(state.protocol);
  const bool strain_clock = state.protocol == dem::Protocol::shear || state.protocol == dem::Protocol::rate_scan;
  auto& f = s.fields;
  f.emplace_back("protocol", std::string(dem::to_string(state.protocol)));
  f.emplace_back("stopped", outcome.status == dem::RunStatus::stopped);
  f.emplace_back("resumed_from", context.resumed_from.value_or(nan));
  f.emplace_back("particles", static_cast<std::int64_t>(sim.particles.size()));
  f.emplace_back("state_hash", dem::state_hash(sim.particles));
  f.emplace_back("simulation_steps", static_cast<std::int64_t>(sim.steps));
  f.emplace_back("neighbor_builds", static_cast<std::int64_t>(outcome.neighbor_builds));
  f.emplace_back("final_max_overlap", outcome.final_measurement.max_overlap);
  if (context.checkpoint) {
    f.emplace_back("checkpoint", *context.checkpoint);
  } else {
    f.emplace_back("checkpoint", nan);
  }
  f.emplace_back(strain_clock ? "strain" : "t_end", outcome.clock);  // reached (flow curves: in the current point)
  for (const auto& e : context.settings) f.push_back(e);
  if (sim.wall.enabled) {
    const double gap = dem::wall_gap(sim.particles);
    f.emplace_back("gap", gap);
    f.emplace_back("final_wall_velocity", sim.wall.velocity);
    f.emplace_back("final_gdot", sim.wall.velocity / gap);
    f.emplace_back("wall_displacement", sim.wall.displacement);
  }
  const auto warn = [&](const dem::SteadyState& p, const std::string& where) {
    if (p.sigma_xy.why) s.warnings.push_back("no error bar for sigma_xy" + where + ": " + *p.sigma_xy.why);
  };
  char line[256];
  s.flow_curve = scan;
  if (scan) {
    f.emplace_back("points_done", static_cast<std::int64_t>(state.points.size()));
    for (std::size_t k = 0; k < state.points.size(); ++k) {
      s.points.push_back(steady_state_fields(state.points[k], true));
      warn(state.points[k], " of point " + std::to_string(k));
    }
    s.text = flow_curve_table(state.points);
    std::snprintf(line, sizeof line, "after %zu of %zu points", state.points.size(), context.points_requested);
  } else {
    for (auto& e : steady_state_fields(outcome.result, false)) f.push_back(std::move(e));
    warn(outcome.result, "");
    const auto& r = outcome.result;
    std::snprintf(line, sizeof line,
                  "sigma_xy = %.6g +- %.2g, mean_gdot = %.6g, pressure = %.6g, Z = %.4f, sliding fraction = %.4f\n",
                  r.sigma_xy.mean, r.sigma_xy.error, r.gamma_dot.mean, r.pressure.mean, r.coordination,
                  r.sliding_fraction);
    s.text = line;
    std::snprintf(line, sizeof line, "at %s%s", strain_clock ? "strain " : "t = ", base::format_value(outcome.clock).c_str());
  }
  if (outcome.status == dem::RunStatus::stopped) s.stopped_at = line;
  return s;
}

}  // namespace rheochaos::recording
