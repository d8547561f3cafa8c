#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::dem {

CollisionResult simulate_collision(const CollisionSettings& s) {
  s.contact.validate();
  base::require_positive("radius", s.radius1);
  base::require_positive("radius", s.radius2);
  base::require_positive("mass", s.mass1);
  base::require_positive("mass", s.mass2);
  base::require_positive("speed", s.speed);
  base::require_positive("steps per contact", s.steps_per_contact);
  if (s.steps_per_contact > 1e6) {
    throw std::invalid_argument("steps per contact = " + base::format_value(s.steps_per_contact) + " must be <= 1e6");
  }
  const double meff = s.mass1 * s.mass2 / (s.mass1 + s.mass2);
  const double w0sq = s.contact.k_n / meff;
  // the undamped overlap's maximum, speed/ω0, bounds the damped one: the disks must not pass
  if (s.speed / std::sqrt(w0sq) > 0.5 * (s.radius1 + s.radius2)) {
    throw std::invalid_argument("speed = " + base::format_value(s.speed) + " overlaps the disks by up to " +
                                base::format_value(s.speed / std::sqrt(w0sq)) +
                                ", more than half their radii's sum: too fast for k_n = " +
                                base::format_value(s.contact.k_n));
  }
  const double g = 0.5 * s.contact.eta_n;
  const double scale = (w0sq > g * g) ? std::numbers::pi / std::sqrt(w0sq - g * g) : std::numbers::pi / std::sqrt(w0sq);
  const double dt = scale / s.steps_per_contact;
  const double rs = s.radius1 + s.radius2;
  const double side = 10.0 * rs + 4.0;
  Particles p;
  const double gap = s.speed * 10.5 * dt;  // touch after ~10 steps
  p.add(0.5 * side - 0.5 * (rs + gap), 0.5 * side, s.radius1, s.mass1);
  p.add(0.5 * side + 0.5 * (rs + gap), 0.5 * side, s.radius2, s.mass2);
  p.vx[0] = s.speed * s.mass2 / (s.mass1 + s.mass2);
  p.vx[1] = -s.speed * s.mass1 / (s.mass1 + s.mass2);
  Box box{side, side, true, 0.0, 0.0};
  SimulationSettings settings;
  settings.contact = s.contact;
  settings.dt = dt;
  settings.skin = 0.1 * rs;
  settings.threads = 1;
  Simulation sim(std::move(p), box, settings);
  const auto overlap = [&] { return rs - std::fabs(sim.particles().x[1] - sim.particles().x[0]); };
  // the normal force the law gives at the current (full-step) state, before clipping
  const auto normal_force = [&] {
    const auto& q = sim.particles();
    const double vn = q.vx[0] - q.vx[1];  // n points from disk 2 to disk 1: (-1, 0); v_n = -(v1 - v2)
    return s.contact.k_n * overlap() - s.contact.eta_n * meff * (-vn);
  };
  double t_start = -1.0, t_end = -1.0;
  double prev_overlap = overlap(), prev_force = 0.0, prev_t = 0.0;
  const auto max_steps = static_cast<std::uint64_t>(50.0 * s.steps_per_contact) + 1000;
  for (std::uint64_t k = 0; k < max_steps; ++k) {
    sim.step();
    const double d = overlap();
    const double t = sim.time();
    if (t_start < 0.0) {
      if (d > 0.0) {
        t_start = prev_t + (t - prev_t) * (-prev_overlap) / (d - prev_overlap);
        prev_force = normal_force();
      }
    } else {
      const double f = normal_force();
      if (s.contact.clip_attractive) {
        if (f <= 0.0) {
          t_end = prev_t + (t - prev_t) * prev_force / (prev_force - f);
          break;
        }
      } else if (d <= 0.0) {
        t_end = prev_t + (t - prev_t) * prev_overlap / (prev_overlap - d);
        break;
      }
      prev_force = f;
    }
    prev_overlap = d;
    prev_t = t;
  }
  if (t_start < 0.0 || t_end < 0.0) throw std::runtime_error("collision did not end (no rebound)");
  // fly apart until no force acts, then read the separation speed
  for (int k = 0; k < 1000000 && overlap() > -1e-9; ++k) sim.step();
  sim.step();
  const auto& q = sim.particles();
  const double after = q.vx[1] - q.vx[0];
  CollisionResult r;
  r.restitution = after / s.speed;
  r.contact_time = t_end - t_start;
  r.dt = dt;
  r.m_eff = meff;
  try {
    r.closed_form = closed_form_collision(s.contact.k_n, s.contact.eta_n, meff, s.contact.clip_attractive);
  } catch (const std::invalid_argument&) {  // overdamped: no rebound in closed form
  }
  return r;
}

}  // namespace rheochaos::dem
