#include "rheochaos/dem/particle_stress.hpp"

#include <array>
#include <numbers>

#include "rheochaos/dem/fields.hpp"

namespace rheochaos::dem {

ParticleStresses particle_stresses(const Snapshot& state) {
  const auto& p = state.particles;
  const auto& l = state.pairs;
  const auto n = p.size();
  std::vector<std::array<double, 4>> moment(n, {0.0, 0.0, 0.0, 0.0});  // xx, xy, yx, yy
  for (std::size_t q = 0; q < l.size(); ++q) {
    if (l.state[q] == 0) continue;
    const auto i = l.first[q], j = l.second[q];
    const auto g = minimum_image(state.box, p.x[i], p.y[i], p.x[j], p.y[j]);
    for (const auto k : {i, j}) {  // r_ij ⊗ F_ij = r_ji ⊗ F_ji: the same half for both
      auto& m = moment[k];
      m[0] += 0.5 * g.dx * l.fx[q];
      m[1] += 0.5 * g.dx * l.fy[q];
      m[2] += 0.5 * g.dy * l.fx[q];
      m[3] += 0.5 * g.dy * l.fy[q];
    }
  }
  const auto e = gradient_extent(p, state.box);
  const double rate = profile_rate(state.box, state.wall, e);
  double free_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.group[i] == Group::free) free_area += std::numbers::pi * p.radius[i] * p.radius[i];
  }
  const double scale = free_area > 0.0 ? state.box.lx * (e.y1 - e.y0) / free_area : 1.0;
  ParticleStresses out;
  out.time = state.time;
  out.x = p.x;
  out.y = p.y;
  out.radius = p.radius;
  out.group = p.group;
  out.area.resize(n);
  out.sigma_xy.resize(n);
  out.pressure.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& m = moment[i];
    if (p.group[i] == Group::free) {
      const double ux = p.vx[i] - rate * (p.y[i] - e.y0), uy = p.vy[i];
      m[0] += p.mass[i] * ux * ux;
      m[1] += p.mass[i] * ux * uy;
      m[2] += p.mass[i] * ux * uy;
      m[3] += p.mass[i] * uy * uy;
    }
    const double a = scale * std::numbers::pi * p.radius[i] * p.radius[i];
    out.area[i] = a;
    out.sigma_xy[i] = -0.5 * (m[1] + m[2]) / a;
    out.pressure[i] = 0.5 * (m[0] + m[3]) / a;
  }
  return out;
}

ParticleStresses particle_stresses(const Simulation& sim) { return particle_stresses(sim.snapshot()); }

}  // namespace rheochaos::dem
