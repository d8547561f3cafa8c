#include "rheochaos/dem/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "rheochaos/base/validation.hpp"
#include "team_sync.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__SSE2__) && !defined(__SANITIZE_THREAD__)
#include <immintrin.h>
#endif

namespace rheochaos::dem {
namespace {

using base::format_value;

inline double wrap(double x, double l) {
  if (x >= l) {
    x -= l;
    if (x >= l) x -= l * std::floor(x / l);
  } else if (x < 0.0) {
    x += l;
    if (x < 0.0) x -= l * std::floor(x / l);
  }
  return (x >= l) ? 0.0 : x;  // x + l may round up to l
}

int thread_count(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_max_threads();
#else
  (void)requested;
  return 1;
#endif
}

}  // namespace

int default_thread_count() { return thread_count(0); }

double shortest_contact_time(const Particles& p, const ContactParameters& c) {
  double mmin = 1.0;
  if (!p.mass.empty()) mmin = *std::min_element(p.mass.begin(), p.mass.end());
  const double meff = 0.5 * mmin;
  const double k = std::max(c.k_n, c.k_t);
  const double w0sq = k / meff;
  const double g = 0.5 * std::max(c.eta_n, c.eta_t);
  const double wsq = w0sq - g * g;
  return std::numbers::pi / std::sqrt(wsq > 0.0 ? wsq : w0sq);
}

void check_time_step(double dt, double contact_time, double min_steps_per_contact) {
  base::require_positive("dt", dt);
  if (dt > contact_time / min_steps_per_contact) {
    throw std::invalid_argument("dt = " + format_value(dt) + " is too large for the binary contact time t_c = " +
                                format_value(contact_time) + " (need dt <= t_c/" +
                                format_value(min_steps_per_contact) + " = " +
                                format_value(contact_time / min_steps_per_contact) + ")");
  }
}

Simulation::Simulation(Particles particles, Box box, SimulationSettings settings)
    : p_(std::move(particles)), box_(box), settings_(settings) {
  settings_.contact.validate();
  base::require_positive("dt", settings_.dt);
  base::require_positive("skin", settings_.skin);
  base::require_positive("box lx", box_.lx);
  base::require_positive("box ly", box_.ly);
  base::require_finite("shear rate", box_.rate);
  const std::size_t n = p_.size();
  if (n == 0) throw std::invalid_argument("no particles");
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    base::require_positive("particle radius", p_.radius[i]);
    base::require_positive("particle mass", p_.mass[i]);
    base::require_finite("particle position", p_.x[i]);
    base::require_finite("particle position", p_.y[i]);
    rmax = std::max(rmax, p_.radius[i]);
  }
  const double need = 2.0 * (2.0 * rmax + settings_.skin);
  if (box_.lx < 2.0 * rmax || (box_.periodic_y && box_.ly < 2.0 * rmax)) {
    throw std::invalid_argument("box " + format_value(box_.lx) + " x " + format_value(box_.ly) +
                                " is smaller than a particle (diameter " + format_value(2.0 * rmax) + ")");
  }
  if (box_.lx < need || (box_.periodic_y && box_.ly < need)) {
    throw std::invalid_argument("box " + format_value(box_.lx) + " x " + format_value(box_.ly) +
                                " too small for the minimum-image convention: each periodic side must be >= " +
                                format_value(need) + " (2 x (largest diameter + skin))");
  }
  check_time_step(settings_.dt, shortest_contact_time(p_, settings_.contact));
  for (std::size_t i = 0; i < n; ++i) {
    p_.x[i] = wrap(p_.x[i], box_.lx);
    if (box_.periodic_y) p_.y[i] = wrap(p_.y[i], box_.ly);
  }
  box_.shift = wrap(box_.shift, box_.lx);
  disp_x_.assign(n, 0.0);
  disp_y_.assign(n, 0.0);
  pair_reach_ = 2.0 * rmax + 2.0 * settings_.skin;
  if (settings_.sort_every > 0) (void)sort_particles();
  rebuild_neighbors();
  compute_forces();
}

void Simulation::rebuild_neighbors() {
  build_pair_list(p_, box_, settings_.skin, pairs_, stats_, settings_.threads);
  index_rows();
  std::fill(disp_x_.begin(), disp_x_.end(), 0.0);
  std::fill(disp_y_.begin(), disp_y_.end(), 0.0);
  max_disp_ = 0.0;
  affine_since_build_ = 0.0;
}

std::vector<std::uint32_t> Simulation::sort_particles() {
  std::vector<std::uint32_t> order = cell_order(p_, box_, settings_.skin);
  if (order.empty()) return order;
  p_.permute(order);
  bodies_valid_ = false;
  std::vector<double> scratch(order.size());
  for (auto* v : {&disp_x_, &disp_y_}) {
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = (*v)[order[k]];
    v->swap(scratch);
  }
  std::vector<std::uint32_t> where(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) where[order[k]] = static_cast<std::uint32_t>(k);
  renumber_pairs(pairs_, where);
  index_rows();
  ++sorts_;
  return order;
}

void Simulation::set_shear_rate(double rate, bool adjust_velocities, bool recompute_forces) {
  base::require_finite("shear rate", rate);
  if (!box_.periodic_y && rate != 0.0) throw std::invalid_argument("shear rate needs a Lees-Edwards (periodic y) box");
  if (adjust_velocities) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (p_.group[i] == Group::free) p_.vx[i] += (rate - box_.rate) * p_.y[i];
    }
    bodies_valid_ = false;
  }
  box_.rate = rate;
  if (recompute_forces) compute_forces();  // the images' velocity jump enters the dashpots
}

void Simulation::impose_shear_profile() {
  const std::size_t n = p_.size();
  double mean = 0.0, count = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.group[i] != Group::free) continue;
    mean += p_.vx[i];
    count += 1.0;
  }
  mean = count > 0.0 ? mean / count : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.group[i] == Group::free) p_.vx[i] += box_.rate * p_.y[i] - mean;
  }
  bodies_valid_ = false;
}

void Simulation::set_wall_drive(const WallDrive& wall) {
  base::require_finite("sigma", wall.sigma);
  base::require_non_negative("wall mass", wall.mass);
  wall_ = wall;
  if (wall_.enabled) {
    if (box_.periodic_y) throw std::invalid_argument("the wall drive needs an open (walls) box");
    set_wall_geometry_from_state();
    if (wall_gap_ <= 0.0) throw std::invalid_argument("the wall drive needs a frozen bottom layer below a wall layer");
  }
  if (wall_.enabled && wall_.mass == 0.0) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (p_.group[i] == Group::wall) wall_.mass += p_.mass[i];
    }
    if (wall_.mass == 0.0) throw std::invalid_argument("wall drive without wall particles");
  }
  compute_forces();
}

void Simulation::set_wall_geometry_from_state() {
  double bottom = std::numeric_limits<double>::lowest(), top = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.group[i] == Group::frozen) bottom = std::max(bottom, p_.y[i] + p_.radius[i]);
    if (p_.group[i] == Group::wall) top = std::min(top, p_.y[i] - p_.radius[i]);
  }
  if (bottom == std::numeric_limits<double>::lowest() || top == std::numeric_limits<double>::max() || top <= bottom) {
    wall_bottom_ = 0.0;
    wall_gap_ = 0.0;
    return;
  }
  wall_bottom_ = bottom;
  wall_gap_ = top - bottom;
}

void Simulation::compute_forces() { evaluate_forces(false, false); }

void Simulation::index_rows() {
  // pairs are sorted by `first`: rows_[i] … rows_[i + 1] are the pairs with first == i
  const std::size_t n = p_.size();
  rows_.assign(n + 1, 0);
  for (const std::uint32_t i : pairs_.first) ++rows_[i + 1];
  for (std::size_t i = 0; i < n; ++i) rows_[i + 1] += rows_[i];
  split_ranges();
}

namespace {

// Everything the force pass reads and writes, passed by value into the threads so that the
// pointers live in registers (a store through the uint8_t state pointer may alias any memory,
// which would otherwise force every shared pointer to be reloaded after it).
struct ForcePass {
  NormalSpringDashpot normal;
  TangentialCundallStrack tangential;
  double dt, hdt;
  bool update_history, kick;
  bool record;  // store every pair's force (the last step of run(), step(), compute_forces)
  Box box;
  const std::uint32_t *first, *second, *off, *inc, *rows;
  double *xi, *pfx, *pfy, *pft;
  std::uint8_t* state;
  double *x, *y;
  const double *rad, *mass, *inertia;
  double *vx, *vy, *om, *fx, *fy, *tq;
  const Group* grp;
  double *dx, *dy;  // displacements since the last build, relative to the affine flow
  BodyCache* body;  // the pair loop's copy of the disks (nullptr: not kept current)
  bool body_state = false;  // body holds x, y, vx, vy, ω (run(n)); Particles is updated at the end
};

// The first half of the next step for one particle: half-kick with its force, drift, and the
// tracked displacement (relative to the affine flow rate·(y − y_ref), so that a steady shear
// does not force rebuilds). `box` has the Lees–Edwards shift of the new time. Returns the
// squared tracked displacement. The same operations in step() and run(n) (results of run(n)
// and n × step() are the same bit for bit).
struct Drift {
  Box box;
  double dt, hdt, flow, y_ref, wall_v;
};
// kBody: the disk's position, velocities, mass and group are read from and written to its
// BodyCache line (run(n), where that copy is the state and Particles is brought up to date at the
// end of a segment: one line per disk instead of eight arrays); else to Particles, with the copy
// refreshed if kept.
template <bool kBody>
inline double kick_drift(const ForcePass& k, const Drift& d, std::ptrdiff_t i) {
  BodyCache* const b = k.body != nullptr ? k.body + i : nullptr;
  double& x = kBody ? b->x : k.x[i];
  double& y = kBody ? b->y : k.y[i];
  double& vx = kBody ? b->vx : k.vx[i];
  double& vy = kBody ? b->vy : k.vy[i];
  double& om = kBody ? b->omega : k.om[i];
  const Group group = kBody ? b->group : k.grp[i];
  double& dx = k.dx[i];
  double& dy = k.dy[i];
  const double dt = d.dt, hdt = d.hdt;
  const Box& box = d.box;
  if (group == Group::free) {
    const double im = 1.0 / (kBody ? b->mass : k.mass[i]);
    vx += k.fx[i] * im * hdt;
    vy += k.fy[i] * im * hdt;
    om += k.tq[i] / k.inertia[i] * hdt;
    const double sx = vx * dt;
    const double sy = vy * dt;
    double xn = x + sx;
    double yn = y + sy;
    dx += sx - d.flow * (y - d.y_ref) * dt;
    dy += sy;
    if (box.periodic_y) {
      const double jump = box.rate * box.ly;
      if (yn >= box.ly) {
        yn -= box.ly;
        xn -= box.shift;
        vx -= jump;
      } else if (yn < 0.0) {
        yn += box.ly;
        xn += box.shift;
        vx += jump;
      }
      if (yn >= box.ly) yn = 0.0;
    }
    x = wrap(xn, box.lx);
    y = yn;
  } else if (group == Group::wall) {
    vx = d.wall_v;
    vy = 0.0;
    om = 0.0;
    dx += (d.wall_v - d.flow * (y - d.y_ref)) * dt;
    x = wrap(x + d.wall_v * dt, box.lx);
  }
  k.fx[i] = 0.0;  // the next pass accumulates the forces from zero
  k.fy[i] = 0.0;
  k.tq[i] = 0.0;
  if (!kBody && b != nullptr) {
    b->x = x;
    b->y = y;
    b->vx = vx;
    b->vy = vy;
    b->omega = om;
  }
  return dx * dx + dy * dy;
}

// The second half-kick of velocity Verlet for particle i, whose force (fx, fy) and the sum of
// its tangential forces (st) are complete.
inline void finish_kick(const ForcePass& k, std::ptrdiff_t i, double sx, double sy, double st) {
  const BodyCache& b = k.body[i];
  const double t = -b.radius * st;
  k.fx[i] = sx;
  k.fy[i] = sy;
  k.tq[i] = t;
  if (k.kick && b.group == Group::free) {
    const double im = 1.0 / b.mass;
    if (k.body_state) {  // no later pair of this pass reads the disk (its pairs are all done)
      BodyCache& bw = k.body[i];
      bw.vx += sx * im * k.hdt;
      bw.vy += sy * im * k.hdt;
      bw.omega += t / k.inertia[i] * k.hdt;
    } else {
      k.vx[i] += sx * im * k.hdt;
      k.vy[i] += sy * im * k.hdt;
      k.om[i] += t / k.inertia[i] * k.hdt;
    }
  }
}

// Pair (a, b) from the two disks' lines: the force on a (px, py), the tangential force ft and,
// where update_history, the tangential spring *xi (0 when apart); returns the contact state (0 apart, 1
// contact, 2 at the Coulomb limit). The one evaluation of a pair's force: the thread owning a
// disk of a pair that spans two threads' ranges evaluates it from copies of the same bits, so
// both get the same force.
inline std::uint8_t contact(const ForcePass& k, const Box& box, const BodyCache& bi, const BodyCache& bj, double* xi,
                            bool update_history, double& px, double& py, double& ft) {
  const PairGeometry g = minimum_image(box, bi.x, bi.y, bj.x, bj.y);
  const double r2 = g.dx * g.dx + g.dy * g.dy;
  const double rs = bi.radius + bj.radius;
  if (r2 >= rs * rs) {
    if (update_history) *xi = 0.0;  // (no load of the spring for a pair apart: it may miss the cache)
    px = 0.0;
    py = 0.0;
    ft = 0.0;
    return 0;
  }
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double nx = g.dx * inv_r;
  const double ny = g.dy * inv_r;
  const double overlap = rs - r;
  const double dvx = bi.vx - bj.vx + g.dvx;
  const double dvy = bi.vy - bj.vy;
  const double vn = dvx * nx + dvy * ny;
  const double vt = -dvx * ny + dvy * nx - (bi.radius * bi.omega + bj.radius * bj.omega);
  double meff;
  if (bi.group == Group::free && bj.group == Group::free) {
    meff = bi.mass * bj.mass / (bi.mass + bj.mass);
  } else {
    meff = (bi.group == Group::free) ? bi.mass : bj.mass;
  }
  const double fn = k.normal.force(overlap, vn, meff);
  bool sliding = false;
  double spring = *xi;
  ft = k.tangential.force(spring, vt, meff, fn, k.dt, sliding);
  if (update_history) *xi = spring;
  px = fn * nx - ft * ny;
  py = fn * ny + ft * nx;
  return sliding ? 2 : 1;
}

// A pair spanning two threads' ranges seen from the thread of its second disk j: the first
// disk's line (index `src` in the array the pass reads it from: the bodies, or inside run(n) the
// published copies) and a private copy of the pair's tangential spring, updated from the same
// inputs as the pair's own slot (which only the first disk's thread writes).
struct Incoming {
  std::uint32_t src, j;
  double xi;
};

// The incoming pairs of the particles [lo, hi): pairs (i < lo, j) in pair order (the first
// entries of each j's incidence list, which is in pair order). src = i.
std::vector<Incoming> incoming_pairs(const ForcePass& k, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  std::vector<std::pair<std::uint32_t, Incoming>> found;
  const std::uint32_t q_lo = k.rows[lo];
  for (std::ptrdiff_t j = lo; j < hi; ++j) {
    for (std::uint32_t s = k.off[j]; s < k.off[j + 1]; ++s) {
      const std::uint32_t q = k.inc[s] >> 1;
      if (q >= q_lo) break;
      found.push_back({q, Incoming{k.first[q], static_cast<std::uint32_t>(j), k.xi[q]}});
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Incoming> out;
  out.reserve(found.size());
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

// The incoming pairs' forces added to their second disks' sums, in pair order: before the pass
// over the range, so that every disk's sum runs over its pairs in increasing pair order, as on
// one thread (the sums start from zero). `src` holds the first disks' lines.
void incoming_pass(const ForcePass& k, std::vector<Incoming>& in, const BodyCache* src) {
  const Box box = k.box;
  const bool update_history = k.update_history;
  for (Incoming& e : in) {
    const std::uint32_t j = e.j;
    double px, py, ft;
    const std::uint8_t s = contact(k, box, src[e.src], k.body[j], &e.xi, update_history, px, py, ft);
    if (s == 0) continue;
    k.fx[j] -= px;
    k.fy[j] -= py;
    k.tq[j] += ft;
  }
}

// A boundary disk's line into the buffer the other threads read at the next step: on x86 with
// non-temporal stores, which write the line without first taking it from the core that read it
// last (in the minutes when a line takes ~300 ns to go between the two vCPUs and back, two
// threads at N = 2000 ran 4 % faster: 1.61–1.63× one thread instead of 1.54–1.56×); the barrier
// orders them (fence_published). Plain stores under ThreadSanitizer, which does not see the
// intrinsics'.
inline void publish_line(BodyCache* to, const BodyCache& from) {
#if defined(__SSE2__) && !defined(__SANITIZE_THREAD__)
  static_assert(sizeof(BodyCache) == 64);
  const auto* s = reinterpret_cast<const double*>(&from);
  auto* d = reinterpret_cast<double*>(to);
  for (int w = 0; w < 8; w += 2) _mm_stream_pd(d + w, _mm_loadu_pd(s + w));
#else
  *to = from;
#endif
}

// Makes the non-temporal stores of publish_line visible before the barrier's release.
inline void fence_published() {
#if defined(__SSE2__) && !defined(__SANITIZE_THREAD__)
  _mm_sfence();
#endif
}

// Where a pass reads the lines of other threads' disks inside run(n): `read` holds the copies
// published at the last step, `slots` the slot of each outgoing pair's second disk in the
// thread's pair order, and the pass publishes its own boundary disks' lines (BodyCache::ghost)
// into `publish` after their drift (two buffers alternate: a thread writes one while the others
// still read the other).
struct Ghosts {
  const BodyCache* read = nullptr;
  const std::uint32_t* slots = nullptr;
  BodyCache* publish = nullptr;
};

// Particles [lo, hi) in blocks of 32: the pairs (i, j > i) of the block's particles in pair
// order, each pair's force added to i's sum and, if j is in the range, to j's (p.fx, p.fy, and
// Σ F_t in p.torque; they start from zero plus the incoming pairs'), then each particle's torque
// and second half-kick — all pairs of particle i are done by then (a pair (a, i) has a < i, and
// no later pair reads i). Every particle's sum thus runs over its pairs in increasing pair
// order, whatever the threads. A pair whose j is in a later thread's range (they come last in
// i's row) adds to i only; j's thread evaluates it too (incoming_pass), so no pair force crosses
// threads. kGhosts (run(n) on several threads): j's line is read from the published copies, and
// the boundary disks are published after their drift. The pair forces are stored only where
// `record` (the last step of run(), step(), compute_forces): they are observable only between
// steps (measure, fields, snapshots), and not storing them spares the pass 24 bytes per pair
// written and read back. (A branch-free contact loop, computing every listed pair and selecting,
// ran at 0.6× this speed: more instructions cost more than the mispredicted contact/sliding
// branches save.)
template <bool kGhosts>
double force_pass(const ForcePass k, std::ptrdiff_t lo, std::ptrdiff_t hi, const Drift* drift, Ghosts gh) {
  const std::uint32_t* const second = k.second;
  const std::uint32_t* const rows = k.rows;
  double* const xi = k.xi;
  double* const pfx = k.pfx;
  double* const pfy = k.pfy;
  double* const pft = k.pft;
  double* const fx = k.fx;
  double* const fy = k.fy;
  double* const tq = k.tq;
  std::uint8_t* const state = k.state;
  BodyCache* const body = k.body;
  const Box box = k.box;
  const bool update_history = k.update_history;
  const bool record = k.record;
  const auto end = static_cast<std::uint32_t>(hi);
  const std::uint32_t* slot = gh.slots;
  double max2 = 0.0;
  constexpr std::ptrdiff_t block = 32;
  for (std::ptrdiff_t b0 = lo; b0 < hi; b0 += block) {
    const std::ptrdiff_t b1 = std::min(hi, b0 + block);
    for (std::ptrdiff_t i = b0; i < b1; ++i) {
      const BodyCache& bi = body[i];
      double sx = fx[i], sy = fy[i], st = tq[i];
      const std::uint32_t q1 = rows[i + 1];
      for (std::uint32_t q = rows[i]; q < q1; ++q) {
        const std::uint32_t j = second[q];
        const bool mine = j < end;
        const BodyCache& bj = (kGhosts && !mine) ? gh.read[*slot++] : body[j];
        // (skipping the stores where the pair was apart already, to keep its lines clean, ran at
        // 0.9x the speed at N = 8000)
        double px, py, ft;
        const std::uint8_t s = contact(k, box, bi, bj, xi + q, update_history, px, py, ft);
        state[q] = s;
        if (record) {
          pfx[q] = px;
          pfy[q] = py;
          pft[q] = ft;
        }
        if (s == 0) continue;  // (0.0 + a = a: the sums skip the apart pairs' zeros)
        sx += px;
        sy += py;
        st += ft;
        if (mine) {
          fx[j] -= px;
          fy[j] -= py;
          tq[j] += ft;
        }
      }
      fx[i] = sx;
      fy[i] = sy;
      tq[i] = st;
    }
    for (std::ptrdiff_t i = b0; i < b1; ++i) {
      finish_kick(k, i, fx[i], fy[i], tq[i]);
      if (drift != nullptr) {
        max2 = std::max(max2, kick_drift<true>(k, *drift, i));
        if (kGhosts && body[i].ghost != BodyCache::kNoGhost) publish_line(gh.publish + body[i].ghost, body[i]);
      }
    }
  }
  return max2;
}

void zero_sums(const ForcePass& k, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  std::fill(k.fx + lo, k.fx + hi, 0.0);
  std::fill(k.fy + lo, k.fy + hi, 0.0);
  std::fill(k.tq + lo, k.tq + hi, 0.0);
}

}  // namespace

namespace {

ForcePass make_pass(const SimulationSettings& settings, const Box& box, PairList& pairs,
                    const std::vector<std::uint32_t>& rows, Particles& p, std::vector<double>& disp_x,
                    std::vector<double>& disp_y, bool update_history, bool kick) {
  const ContactParameters& c = settings.contact;
  return ForcePass{NormalSpringDashpot{c.k_n, c.eta_n, c.clip_attractive},
                   TangentialCundallStrack{c.k_t, c.eta_t, c.mu},
                   settings.dt,
                   0.5 * settings.dt,
                   update_history,
                   kick,
                   true,
                   box,
                   pairs.first.data(),
                   pairs.second.data(),
                   pairs.offsets.data(),
                   pairs.incident.data(),
                   rows.data(),
                   pairs.xi.data(),
                   pairs.fx.data(),
                   pairs.fy.data(),
                   pairs.ft.data(),
                   pairs.state.data(),
                   p.x.data(),
                   p.y.data(),
                   p.radius.data(),
                   p.mass.data(),
                   p.inertia.data(),
                   p.vx.data(),
                   p.vy.data(),
                   p.omega.data(),
                   p.fx.data(),
                   p.fy.data(),
                   p.torque.data(),
                   p.group.data(),
                   disp_x.data(),
                   disp_y.data(),
                   nullptr};
}

// Thread `part` of `team` owns the particles [split(part), split(part + 1)): equal pair counts.
std::ptrdiff_t split_at(const std::uint32_t* rows, std::ptrdiff_t n, int part, int team) {
  if (part <= 0) return 0;
  if (part >= team) return n;
  const std::uint32_t m = rows[n];
  const std::uint64_t target = static_cast<std::uint64_t>(m) * static_cast<std::uint64_t>(part) / static_cast<std::uint64_t>(team);
  return std::lower_bound(rows, rows + n, static_cast<std::uint32_t>(target)) - rows;
}

// The calling thread's number, the team's size and the particles [lo, hi) it owns: from
// `splits` (Simulation::split_ranges) if made for this team, else split_at; called inside a
// parallel region.
struct ThreadSlice {
  int thread = 0, team = 1;
  std::ptrdiff_t lo = 0, hi = 0;
};
ThreadSlice thread_slice(const std::uint32_t* rows, std::ptrdiff_t n, const std::vector<std::ptrdiff_t>& splits) {
  ThreadSlice s;
#ifdef _OPENMP
  s.thread = omp_get_thread_num();
  s.team = omp_get_num_threads();
#endif
  if (splits.size() == static_cast<std::size_t>(s.team) + 1) {
    s.lo = splits[static_cast<std::size_t>(s.thread)];
    s.hi = splits[static_cast<std::size_t>(s.thread) + 1];
  } else {
    s.lo = split_at(rows, n, s.thread, s.team);
    s.hi = split_at(rows, n, s.thread + 1, s.team);
  }
  return s;
}

// The Lees–Edwards shift one step later.
double next_shift(const Box& b, double dt) {
  const double ds = b.rate * b.ly * dt;
  return (b.periodic_y && ds != 0.0) ? wrap(b.shift + ds, b.lx) : b.shift;
}

// The per-step barrier of run(n), which also reduces the largest displacement: one cache line
// per thread holding its arrival count and its value (two slots: a thread may post step s + 1
// while a slower one still reads step s); a thread posts its line and waits for the others'
// (each line crosses to each other thread once per step). It spins briefly, then yields the
// core (on a loaded machine a thread spinning for a descheduled one would hold the core).
struct alignas(64) StepFlag {
  std::atomic<std::uint64_t> arrived{0};
  double value[2] = {0.0, 0.0};
};

inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Posts thread t's arrival at step `count` (1, 2, …) with `mine`; returns the largest value of
// the team at that step once every thread has arrived.
double arrive_and_max(StepFlag* flags, int team, int t, std::uint64_t count, double mine) {
  const std::size_t slot = count & 1u;
  flags[t].value[slot] = mine;
  fence_published();
  flags[t].arrived.store(count, std::memory_order_release);
  double m = mine;
  for (int u = 0; u < team; ++u) {
    if (u == t) continue;
    int spins = 0;
    while (flags[u].arrived.load(std::memory_order_acquire) < count) {
      if (++spins < 4000) {
        spin_pause();
      } else {
        std::this_thread::yield();
      }
    }
    m = std::max(m, flags[u].value[slot]);
  }
  return m;
}

}  // namespace

void Simulation::split_ranges() {
  // Equal work per thread: a thread evaluates the pairs of its rows and, a second time, the pairs
  // reaching into its range from an earlier one (counted with the equal-pair split, which the
  // balanced one moves by a few disks only).
  const int team = team_size();
  splits_.clear();
  if (team < 2) return;
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
  const std::uint32_t* rows = rows_.data();
  std::vector<std::uint32_t> owner(static_cast<std::size_t>(n));
  for (int t = 0; t < team; ++t) {
    const std::ptrdiff_t lo = split_at(rows, n, t, team), hi = split_at(rows, n, t + 1, team);
    std::fill(owner.begin() + lo, owner.begin() + hi, static_cast<std::uint32_t>(t));
  }
  std::vector<std::uint64_t> work(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const std::uint32_t j = pairs_.second[q];
    if (owner[pairs_.first[q]] != owner[j]) ++work[j + 1];
  }
  for (std::ptrdiff_t i = 0; i < n; ++i) work[static_cast<std::size_t>(i) + 1] += work[static_cast<std::size_t>(i)] + (rows[i + 1] - rows[i]);
  // shares in proportion to the threads' measured rates (run_segment), where known
  std::vector<double> share(static_cast<std::size_t>(team), 1.0);
  if (thread_rate_.size() == share.size()) share = thread_rate_;
  double sum = 0.0;
  for (const double r : share) sum += r;
  splits_.assign(static_cast<std::size_t>(team) + 1, n);
  splits_[0] = 0;
  double below = 0.0;
  for (int t = 1; t < team; ++t) {
    below += share[static_cast<std::size_t>(t) - 1];
    const auto target = static_cast<std::uint64_t>(static_cast<double>(work.back()) * below / sum);
    splits_[static_cast<std::size_t>(t)] = std::lower_bound(work.begin(), work.end() - 1, target) - work.begin();
  }
}

void Simulation::update_thread_rates(const std::vector<double>& work, const std::vector<double>& seconds) {
  // The pairs a thread evaluated per second of its passes (without the barrier's wait), smoothed
  // over segments and kept within a factor 2 of the mean: the next splits give each thread work in
  // proportion (the cost of a pair evaluated twice, of reading the boundary lines, of a core shared
  // with another job). Any split gives the same bits.
  const std::size_t team = work.size();
  std::vector<double> rate(team, 0.0);
  double mean = 0.0;
  for (std::size_t t = 0; t < team; ++t) {
    if (!(seconds[t] > 0.0) || !(work[t] > 0.0)) return;
    rate[t] = work[t] / seconds[t];
    mean += rate[t] / static_cast<double>(team);
  }
  if (thread_rate_.size() != team) thread_rate_.assign(team, mean);
  for (std::size_t t = 0; t < team; ++t) {
    const double r = std::clamp(rate[t], 0.5 * mean, 2.0 * mean);
    thread_rate_[t] = 0.5 * (thread_rate_[t] + r);
  }
}

int Simulation::team_size() const {
  return std::max(1, std::min<int>(thread_count(settings_.threads), static_cast<int>(p_.size())));
}

void Simulation::refresh_bodies() {
  const std::size_t n = p_.size();
  bodies_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bodies_[i] = BodyCache{p_.x[i], p_.y[i], p_.vx[i], p_.vy[i], p_.omega[i], p_.radius[i], p_.mass[i], p_.group[i]};
  }
  bodies_valid_ = true;
}

void Simulation::evaluate_forces(bool update_history, bool kick) {
  if (!bodies_valid_) refresh_bodies();
  ForcePass k = make_pass(settings_, box_, pairs_, rows_, p_, disp_x_, disp_y_, update_history, kick);
  k.body = bodies_.data();
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
  const std::uint32_t* rows = rows_.data();
  const int nt = team_size();
  // One pass over the particles (force_pass); a thread owns the particles [lo, hi), split at
  // equal pair counts, and evaluates the pairs (i < lo, j in its range) itself first
  // (incoming_pass): the lines are not written during this pass (the kick goes to Particles),
  // and the one barrier keeps the first disks' threads from updating the springs before.
  const char fork = 0, barrier = 0;  // (ThreadSanitizer's view of the team: team_sync.hpp)
  detail::team_fork(&fork);
#pragma omp parallel num_threads(nt)
  {
    detail::team_enter(&fork);
    const auto [t, team, lo, hi] = thread_slice(rows, n, splits_);
    (void)t;
    zero_sums(k, lo, hi);
    if (team > 1) {
      std::vector<Incoming> in = incoming_pairs(k, lo, hi);
      incoming_pass(k, in, k.body);
      detail::team_release(&barrier);
#pragma omp barrier
      detail::team_acquire(&barrier);
    }
    (void)force_pass<false>(k, lo, hi, nullptr, Ghosts{});
    detail::team_leave(&fork);
  }  // omp parallel
  detail::team_join(&fork);
  wall_force_ = 0.0;
  if (wall_.enabled) {
    const Group* grp = p_.group.data();
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (grp[i] == Group::wall) wall_force_ += p_.fx[static_cast<std::size_t>(i)];
    }
  }
}

void Simulation::integrate_first_half() {
  const double dt = settings_.dt;
  const double hdt = 0.5 * dt;
  box_.shift = next_shift(box_, dt);
  double wall_v = 0.0;
  if (wall_.enabled) {
    wall_.velocity += (wall_.sigma * box_.lx + wall_force_) / wall_.mass * hdt;
    wall_.displacement += wall_.velocity * dt;
    wall_v = wall_.velocity;
  }
  // the affine part of a pair's relative motion is bounded by |flow|·(reach of a listed pair)
  // per unit time and accumulated separately
  Drift d{box_, dt, hdt, box_.rate, 0.0, wall_v};
  if (!box_.periodic_y) {
    d.flow = wall_gap_ > 0.0 ? wall_.velocity / wall_gap_ : 0.0;
    d.y_ref = wall_bottom_;
  }
  affine_since_build_ += std::fabs(d.flow) * pair_reach_ * dt;
  ForcePass k = make_pass(settings_, box_, pairs_, rows_, p_, disp_x_, disp_y_, true, true);
  if (bodies_valid_) k.body = bodies_.data();
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
  const int nt = team_size();
  std::vector<StepFlag> max_of(static_cast<std::size_t>(nt));  // (a line per thread; the reduction by hand, which ThreadSanitizer sees)
  const char fork = 0;
  detail::team_fork(&fork);
#pragma omp parallel num_threads(nt)
  {
    detail::team_enter(&fork);
    const int t = detail::team_thread();
    double mine = 0.0;
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t i = 0; i < n; ++i) mine = std::max(mine, kick_drift<false>(k, d, i));
    max_of[static_cast<std::size_t>(t)].value[0] = mine;
    detail::team_leave(&fork);
  }  // omp parallel
  detail::team_join(&fork);
  double max2 = 0.0;
  for (const StepFlag& f : max_of) max2 = std::max(max2, f.value[0]);
  max_disp_ = std::sqrt(max2);
  time_ += dt;
  if (box_.periodic_y) strain_ += box_.rate * dt;
}

void Simulation::integrate_second_half() {
  // the free particles were kicked in the gather loop; here the rigid wall
  if (!wall_.enabled) return;
  const double hdt = 0.5 * settings_.dt;
  wall_.velocity += (wall_.sigma * box_.lx + wall_force_) / wall_.mass * hdt;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.group[i] == Group::wall) {
      p_.vx[i] = wall_.velocity;
      if (bodies_valid_) bodies_[i].vx = wall_.velocity;
    }
  }
}

bool Simulation::needs_rebuild() const {
  // the Lees–Edwards images move with the affine flow of their own height, so the shift of the
  // boundary needs no separate criterion
  return 2.0 * max_disp_ + affine_since_build_ >= settings_.skin;
}

bool Simulation::sort_due(std::uint64_t step) const {
  return settings_.sort_every > 0 && step % settings_.sort_every == 0;
}

void Simulation::step() {
  integrate_first_half();
  const bool sort = sort_due(steps_ + 1);
  if (sort) (void)sort_particles();
  if (sort || needs_rebuild()) rebuild_neighbors();
  evaluate_forces(true, true);
  integrate_second_half();
  ++steps_;
}

void Simulation::run(std::uint64_t n_steps) {
  if (n_steps == 0) return;
  if (wall_.enabled) {  // the wall's kick needs the summed wall force between the passes
    for (std::uint64_t s = 0; s < n_steps; ++s) step();
    return;
  }
  integrate_first_half();
  std::uint64_t left = n_steps;
  while (left > 0) {
    const bool sort = sort_due(steps_ + 1);
    if (sort) (void)sort_particles();
    if (sort || needs_rebuild()) rebuild_neighbors();
    left -= run_segment(left);
  }
}

std::uint64_t Simulation::run_segment(std::uint64_t left) {
  // Steps of one team of threads without a rebuild: per step one sweep over the thread's range —
  // the incoming pairs (first disk in an earlier thread's range), the pairs, the sums, the second
  // half-kick and, disk by disk as each is complete, the first half (kick, drift) of the next
  // step —, then one barrier that also reduces the largest displacement for the rebuild decision
  // (taken alike by every thread). Each thread evaluates every pair of its disks (a pair spanning
  // two ranges twice, once by each thread, from the same bits), so no pair force crosses threads;
  // what crosses is the boundary disks' lines, which their threads publish after the drift into
  // one of two buffers (the other threads read the previous step's buffer meanwhile). Between the
  // barriers the disks' positions and velocities live in their BodyCache lines only (one 64-byte
  // line per disk and step instead of eight arrays); Particles is brought up to date at the end.
  // Returns the steps done: until the last step of run() (no first half after it) or a rebuild or
  // sort is due (the next step's first half is then done). (The fused sweep ran at 0.9x the speed
  // of two sweeps in an earlier round, when it streamed ~25 arrays; with the BodyCache as the
  // state it streams ~11, runs as fast as two sweeps and has 38 % fewer simulated L2 misses at
  // N = 32 000: notes/dem.md.)
  if (!bodies_valid_) refresh_bodies();
  ForcePass k = make_pass(settings_, box_, pairs_, rows_, p_, disp_x_, disp_y_, true, true);
  k.body = bodies_.data();
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
  const std::uint32_t* rows = rows_.data();
  const int nt = team_size();
  const double dt = settings_.dt;
  const double flow = box_.periodic_y ? box_.rate : (wall_gap_ > 0.0 ? wall_.velocity / wall_gap_ : 0.0);
  const double y_ref = box_.periodic_y ? 0.0 : wall_bottom_;
  const double affine_step = std::fabs(flow) * pair_reach_ * dt;
  const double skin = settings_.skin;
  const std::uint64_t first_step = steps_ + 1;  // the step number of the segment's first pass
  std::vector<StepFlag> flags(static_cast<std::size_t>(nt));
  std::vector<std::uint32_t> published(static_cast<std::size_t>(nt) + 1, 0);  // published lines per thread, then offsets
  std::vector<double> work(static_cast<std::size_t>(nt), 0.0), seconds(static_cast<std::size_t>(nt), 0.0);
  std::uint64_t done = 0;
  double shift = box_.shift, max2 = 0.0;
  const char fork = 0, barrier = 0;  // (ThreadSanitizer's view of the team: team_sync.hpp)
  detail::team_fork(&fork);
#pragma omp parallel num_threads(nt)
  {
    detail::team_enter(&fork);
    const auto [t, team, lo, hi] = thread_slice(rows, n, splits_);
    BodyCache* const body = k.body;
    zero_sums(k, lo, hi);  // (zero already after the first half; kept for robustness)
    // The boundary disks: those with a pair evaluated by another thread (a pair from an earlier
    // range, or one into a later range: the last of its row). Counted, then given consecutive
    // slots in the buffers of published lines.
    std::vector<Incoming> in;
    std::vector<std::uint32_t> pub, slots;
    if (team > 1) {
      in = incoming_pairs(k, lo, hi);  // (the springs copied before any thread updates them)
      const std::uint32_t q_lo = rows[lo];
      const auto end = static_cast<std::uint32_t>(hi);
      for (std::ptrdiff_t i = lo; i < hi; ++i) {
        const bool from_earlier = k.off[i] < k.off[i + 1] && (k.inc[k.off[i]] >> 1) < q_lo;
        const bool into_later = rows[i] < rows[i + 1] && k.second[rows[i + 1] - 1] >= end;
        body[i].ghost = BodyCache::kNoGhost;
        if (from_earlier || into_later) pub.push_back(static_cast<std::uint32_t>(i));
      }
      published[static_cast<std::size_t>(t) + 1] = static_cast<std::uint32_t>(pub.size());
      detail::team_release(&barrier);
#pragma omp barrier
      detail::team_acquire(&barrier);
      if (t == 0) {
        for (int u = 0; u < team; ++u) published[static_cast<std::size_t>(u) + 1] += published[static_cast<std::size_t>(u)];
        for (auto& g : ghosts_) {
          if (g.size() < published.back()) g.resize(published.back());
        }
      }
      detail::team_release(&barrier);
#pragma omp barrier
      detail::team_acquire(&barrier);
      const std::uint32_t base = published[static_cast<std::size_t>(t)];
      for (std::size_t s = 0; s < pub.size(); ++s) {
        body[pub[s]].ghost = base + static_cast<std::uint32_t>(s);
        ghosts_[0][base + s] = body[pub[s]];
      }
      detail::team_release(&barrier);
#pragma omp barrier
      detail::team_acquire(&barrier);
      for (Incoming& e : in) e.src = body[e.src].ghost;  // (a field no pass writes)
      for (std::ptrdiff_t i = lo; i < hi; ++i) {  // the outgoing pairs' second disks, in pair order
        for (std::uint32_t q = rows[i]; q < rows[i + 1]; ++q) {
          if (k.second[q] >= end) slots.push_back(body[k.second[q]].ghost);
        }
      }
    }
    ForcePass pass = k;
    pass.body_state = true;
    Drift d{box_, dt, 0.5 * dt, flow, y_ref, 0.0};
    std::chrono::steady_clock::duration busy{};  // in the passes (for the next splits)
    double affine = affine_since_build_;
    std::uint64_t steps = 0;
    double reduced = 0.0;
    for (;;) {
      const bool last = steps + 1 == left;
      d.box.shift = next_shift(pass.box, dt);
      pass.record = last;  // the pair forces are observable after run() only
      double mine = 0.0;
      if (team > 1) {
        const std::size_t now = steps & 1u;
        const auto t0 = std::chrono::steady_clock::now();
        incoming_pass(pass, in, ghosts_[now].data());
        mine = force_pass<true>(pass, lo, hi, last ? nullptr : &d,
                                Ghosts{ghosts_[now].data(), slots.data(), ghosts_[now ^ 1u].data()});
        busy += std::chrono::steady_clock::now() - t0;
      } else {
        mine = force_pass<false>(pass, lo, hi, last ? nullptr : &d, Ghosts{});
      }
      ++steps;
      if (last) break;
      reduced = team > 1 ? arrive_and_max(flags.data(), team, t, steps, mine) : mine;
      pass.box.shift = d.box.shift;
      affine += affine_step;
      if (sort_due(first_step + steps) || 2.0 * std::sqrt(reduced) + affine >= skin) break;
    }
    for (std::ptrdiff_t i = lo; i < hi; ++i) {  // Particles up to date
      const BodyCache& b = body[i];
      k.x[i] = b.x;
      k.y[i] = b.y;
      k.vx[i] = b.vx;
      k.vy[i] = b.vy;
      k.om[i] = b.omega;
    }
    work[static_cast<std::size_t>(t)] = static_cast<double>(rows[hi] - rows[lo] + in.size()) * static_cast<double>(steps);
    seconds[static_cast<std::size_t>(t)] = std::chrono::duration<double>(busy).count();
    if (t == 0) {
      done = steps;
      max2 = reduced;
      shift = pass.box.shift;
    }
    detail::team_leave(&fork);
  }  // omp parallel
  detail::team_join(&fork);
  if (nt > 1 && done >= 8) update_thread_rates(work, seconds);
  // the clock, in the order step() advances it
  const bool drifted = done < left;
  for (std::uint64_t s = 0; s < done; ++s) {
    if (s + 1 == done && !drifted) break;
    affine_since_build_ += affine_step;
    time_ += dt;
    if (box_.periodic_y) strain_ += box_.rate * dt;
  }
  box_.shift = shift;
  if (drifted || done > 1) max_disp_ = std::sqrt(max2);
  steps_ += done;
  wall_force_ = 0.0;
  return done;
}

Measurement Simulation::measure() const {
  Measurement out;
  out.time = time_;
  out.strain = strain_;
  const std::size_t n = p_.size();
  double y_bottom = 0.0, y_top = box_.ly;
  if (!box_.periodic_y) {
    y_bottom = std::numeric_limits<double>::lowest();
    y_top = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < n; ++i) {
      if (p_.group[i] == Group::frozen) y_bottom = std::max(y_bottom, p_.y[i] + p_.radius[i]);
      if (p_.group[i] == Group::wall) y_top = std::min(y_top, p_.y[i] - p_.radius[i]);
    }
    if (y_bottom == std::numeric_limits<double>::lowest()) y_bottom = 0.0;
    if (y_top == std::numeric_limits<double>::max()) y_top = box_.ly;
  }
  const double area = box_.lx * (y_top - y_bottom);
  std::array<double, 4> c{};
  std::uint64_t contacts = 0, sliding = 0;
  double elastic = 0.0, max_overlap = 0.0;
  const ContactParameters& cp = settings_.contact;
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    if (pairs_.state[q] == 0) continue;
    const auto i = pairs_.first[q];
    const auto j = pairs_.second[q];
    const PairGeometry g = minimum_image(box_, p_.x[i], p_.y[i], p_.x[j], p_.y[j]);
    c[0] += g.dx * pairs_.fx[q];
    c[1] += g.dx * pairs_.fy[q];
    c[2] += g.dy * pairs_.fx[q];
    c[3] += g.dy * pairs_.fy[q];
    ++contacts;
    if (pairs_.state[q] == 2) ++sliding;
    const double rs = p_.radius[i] + p_.radius[j];
    const double overlap = rs - std::sqrt(g.dx * g.dx + g.dy * g.dy);
    elastic += 0.5 * cp.k_n * overlap * overlap + 0.5 * cp.k_t * pairs_.xi[q] * pairs_.xi[q];
    max_overlap = std::max(max_overlap, overlap / rs);
  }
  std::array<double, 4> k{};
  double ekin = 0.0;
  std::size_t n_free = 0;
  double rate = box_.rate;
  if (!box_.periodic_y && y_top > y_bottom) rate = wall_.velocity / (y_top - y_bottom);
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.group[i] != Group::free) continue;
    ++n_free;
    const double ux = p_.vx[i] - rate * (p_.y[i] - y_bottom);
    const double uy = p_.vy[i];
    const double m = p_.mass[i];
    k[0] += m * ux * ux;
    k[1] += m * ux * uy;
    k[2] += m * ux * uy;
    k[3] += m * uy * uy;
    ekin += 0.5 * m * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]) +
            0.5 * p_.inertia[i] * p_.omega[i] * p_.omega[i];
  }
  for (int a = 0; a < 4; ++a) {
    out.contact[a] = c[a] / area;
    out.kinetic[a] = k[a] / area;
  }
  const double pxy = 0.5 * (out.contact[1] + out.contact[2]) + out.kinetic[1];
  out.sigma_xy = -pxy;
  out.pressure = 0.5 * (out.contact[0] + out.contact[3] + out.kinetic[0] + out.kinetic[3]);
  out.contacts = contacts;
  out.coordination = n_free ? 2.0 * static_cast<double>(contacts) / static_cast<double>(n_free) : 0.0;
  out.sliding_fraction = contacts ? static_cast<double>(sliding) / static_cast<double>(contacts) : 0.0;
  out.kinetic_energy = ekin;
  out.elastic_energy = elastic;
  out.max_overlap = max_overlap;
  return out;
}

Snapshot Simulation::snapshot() const {
  Snapshot s;
  s.particles = p_;
  s.box = box_;
  s.pairs = pairs_;
  s.disp_x = disp_x_;
  s.disp_y = disp_y_;
  s.shift_since_build = affine_since_build_;
  s.time = time_;
  s.strain = strain_;
  s.steps = steps_;
  s.builds = stats_.builds;
  s.wall = wall_;
  return s;
}

void Simulation::restore(const Snapshot& s) {
  if (s.particles.size() != s.disp_x.size() || s.particles.size() != s.disp_y.size() ||
      s.pairs.offsets.size() != s.particles.size() + 1) {
    throw std::invalid_argument("inconsistent snapshot");
  }
  p_ = s.particles;
  bodies_valid_ = false;
  box_ = s.box;
  pairs_ = s.pairs;
  index_rows();
  disp_x_ = s.disp_x;
  disp_y_ = s.disp_y;
  affine_since_build_ = s.shift_since_build;
  time_ = s.time;
  strain_ = s.strain;
  steps_ = s.steps;
  stats_.builds = s.builds;
  set_wall_geometry_from_state();
  wall_ = s.wall;
  double max2 = 0.0;
  for (std::size_t i = 0; i < disp_x_.size(); ++i) max2 = std::max(max2, disp_x_[i] * disp_x_[i] + disp_y_[i] * disp_y_[i]);
  max_disp_ = std::sqrt(max2);
  wall_force_ = 0.0;
  if (wall_.enabled) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (p_.group[i] == Group::wall) wall_force_ += p_.fx[i];
    }
  }
}

}  // namespace rheochaos::dem
