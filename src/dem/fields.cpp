#include "rheochaos/dem/fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rheochaos::dem {
namespace {

// per-bin accumulation of the pressure tensor (xx, xy, yx, yy) times area, and contact counts
struct Accumulator {
  std::vector<double> pxx, pxy, pyx, pyy, contacts, sliding;
  explicit Accumulator(std::size_t n) : pxx(n), pxy(n), pyx(n), pyy(n), contacts(n), sliding(n) {}
};

template <class BinOf>
void accumulate(const Simulation& sim, const BinOf& bin_of, double rate_profile, double y_ref, Accumulator& a) {
  const auto& p = sim.particles();
  const auto& l = sim.pairs();
  for (std::size_t q = 0; q < l.size(); ++q) {
    if (l.state[q] == 0) continue;
    const auto i = l.first[q], j = l.second[q];
    const auto g = minimum_image(sim.box(), p.x[i], p.y[i], p.x[j], p.y[j]);
    const double xx = g.dx * l.fx[q], xy = g.dx * l.fy[q], yx = g.dy * l.fx[q], yy = g.dy * l.fy[q];
    const bool slide = l.state[q] == 2;
    for (const auto k : {i, j}) {
      const long b = bin_of(k);
      if (b < 0) continue;
      const auto u = static_cast<std::size_t>(b);
      a.pxx[u] += 0.5 * xx;
      a.pxy[u] += 0.5 * xy;
      a.pyx[u] += 0.5 * yx;
      a.pyy[u] += 0.5 * yy;
      a.contacts[u] += 0.5;
      if (slide) a.sliding[u] += 0.5;
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.group[i] != Group::free) continue;
    const long b = bin_of(i);
    if (b < 0) continue;
    const auto u = static_cast<std::size_t>(b);
    const double ux = p.vx[i] - rate_profile * (p.y[i] - y_ref);
    const double uy = p.vy[i];
    a.pxx[u] += p.mass[i] * ux * ux;
    a.pxy[u] += p.mass[i] * ux * uy;
    a.pyx[u] += p.mass[i] * ux * uy;
    a.pyy[u] += p.mass[i] * uy * uy;
  }
}

GradientExtent gradient_extent(const Simulation& sim) { return dem::gradient_extent(sim.particles(), sim.box()); }

double profile_rate(const Simulation& sim, const GradientExtent& e) { return dem::profile_rate(sim.box(), sim.wall(), e); }

}  // namespace

GradientExtent gradient_extent(const Particles& p, const Box& box) {
  if (box.periodic_y) return {0.0, box.ly};
  double lo = std::numeric_limits<double>::lowest(), hi = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.group[i] == Group::frozen) lo = std::max(lo, p.y[i] + p.radius[i]);
    if (p.group[i] == Group::wall) hi = std::min(hi, p.y[i] - p.radius[i]);
  }
  if (lo == std::numeric_limits<double>::lowest() || hi == std::numeric_limits<double>::max() || hi <= lo) {
    return {0.0, box.ly};
  }
  return {lo, hi};
}

double profile_rate(const Box& box, const WallDrive& wall, const GradientExtent& e) {
  if (box.periodic_y) return box.rate;
  return (e.y1 > e.y0) ? wall.velocity / (e.y1 - e.y0) : 0.0;
}

Profiles gradient_profiles(const Simulation& sim, int bins) {
  if (bins < 2) throw std::invalid_argument("profiles need at least 2 bins, got " + std::to_string(bins));
  const auto e = gradient_extent(sim);
  const double h = (e.y1 - e.y0) / bins;
  const auto& p = sim.particles();
  const auto nb = static_cast<std::size_t>(bins);
  const auto bin_of = [&](std::size_t i) -> long {
    if (p.group[i] != Group::free && !sim.box().periodic_y) return -1;
    const auto b = static_cast<long>(std::floor((p.y[i] - e.y0) / h));
    return std::clamp(b, 0L, static_cast<long>(bins) - 1);
  };
  Accumulator a(nb);
  const double rate = profile_rate(sim, e);
  accumulate(sim, bin_of, rate, e.y0, a);
  Profiles out;
  std::vector<double> vsum(nb, 0.0), msum(nb, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long b = bin_of(i);
    if (b < 0) continue;
    vsum[static_cast<std::size_t>(b)] += p.mass[i] * p.vx[i];
    msum[static_cast<std::size_t>(b)] += p.mass[i];
  }
  const double area = sim.box().lx * h;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t b = 0; b < nb; ++b) {
    out.y.push_back(e.y0 + (static_cast<double>(b) + 0.5) * h);
    out.sigma_xy.push_back(-0.5 * (a.pxy[b] + a.pyx[b]) / area);
    out.pressure.push_back(0.5 * (a.pxx[b] + a.pyy[b]) / area);
    out.sliding.push_back(a.contacts[b] > 0.0 ? a.sliding[b] / a.contacts[b] : 0.0);
    out.vx.push_back(msum[b] > 0.0 ? vsum[b] / msum[b] : nan);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b == 0 ? 0 : b - 1;
    const std::size_t hi = b + 1 == nb ? b : b + 1;
    out.gamma_dot.push_back((out.vx[hi] - out.vx[lo]) / (out.y[hi] - out.y[lo]));
  }
  return out;
}

StressMap stress_map(const Simulation& sim, int nx, int ny) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("stress map needs at least 1 x 1 cells");
  const auto e = gradient_extent(sim);
  StressMap m;
  m.nx = nx;
  m.ny = ny;
  m.x0 = 0.0;
  m.y0 = e.y0;
  m.dx = sim.box().lx / nx;
  m.dy = (e.y1 - e.y0) / ny;
  const auto& p = sim.particles();
  const auto bin_of = [&](std::size_t i) -> long {
    if (p.group[i] != Group::free && !sim.box().periodic_y) return -1;
    const long cx = std::clamp(static_cast<long>(std::floor(p.x[i] / m.dx)), 0L, static_cast<long>(nx) - 1);
    const long cy = std::clamp(static_cast<long>(std::floor((p.y[i] - e.y0) / m.dy)), 0L, static_cast<long>(ny) - 1);
    return cy * nx + cx;
  };
  const auto n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  Accumulator a(n);
  accumulate(sim, bin_of, profile_rate(sim, e), e.y0, a);
  const double area = m.dx * m.dy;
  for (std::size_t c = 0; c < n; ++c) {
    m.sigma_xy.push_back(-0.5 * (a.pxy[c] + a.pyx[c]) / area);
    m.pressure.push_back(0.5 * (a.pxx[c] + a.pyy[c]) / area);
  }
  return m;
}

}  // namespace rheochaos::dem
