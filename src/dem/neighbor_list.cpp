#include "rheochaos/dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "team_sync.hpp"

namespace rheochaos::dem {
namespace {

using Key = std::uint64_t;
inline Key make_key(std::uint32_t a, std::uint32_t b) { return (static_cast<Key>(a) << 32) | b; }

inline bool both_fixed(const Particles& p, std::size_t i, std::size_t j) {
  return p.group[i] != Group::free && p.group[j] != Group::free;
}

inline void consider(const Particles& p, const Box& box, double skin, std::size_t i, std::size_t j,
                     std::vector<Key>& out) {
  if (both_fixed(p, i, j)) return;
  const auto g = minimum_image(box, p.x[i], p.y[i], p.x[j], p.y[j]);
  const double rc = p.radius[i] + p.radius[j] + skin;
  if (g.dx * g.dx + g.dy * g.dy < rc * rc) {
    const auto a = static_cast<std::uint32_t>(std::min(i, j));
    const auto b = static_cast<std::uint32_t>(std::max(i, j));
    out.push_back(make_key(a, b));
  }
}

// The per-particle incidence lists (offsets, incident) of the pair list in `pairs`.
void index_incidence(std::size_t n, PairList& pairs) {
  const std::size_t m = pairs.size();
  pairs.offsets.assign(n + 1, 0);
  for (std::size_t q = 0; q < m; ++q) {
    ++pairs.offsets[pairs.first[q] + 1];
    ++pairs.offsets[pairs.second[q] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) pairs.offsets[i + 1] += pairs.offsets[i];
  pairs.incident.resize(2 * m);
  std::vector<std::uint32_t> fill(pairs.offsets.begin(), pairs.offsets.end() - 1);
  // pair order is sorted, so each particle's incidence is in increasing pair index: fixed order
  for (std::size_t q = 0; q < m; ++q) {
    const auto qq = static_cast<std::uint32_t>(q);
    pairs.incident[fill[pairs.first[q]]++] = qq << 1;
    pairs.incident[fill[pairs.second[q]]++] = (qq << 1) | 1u;
  }
}

// Replaces `pairs` by the sorted keys, carrying the history of pairs that persist (merge of two
// sorted sequences), and builds the incidence lists.
void install(std::vector<Key>& keys, std::size_t n, PairList& pairs) {
  if (!std::is_sorted(keys.begin(), keys.end())) std::sort(keys.begin(), keys.end());
  const std::size_t m = keys.size();
  std::vector<std::uint32_t> first(m), second(m);
  std::vector<double> xi(m, 0.0);
  std::vector<std::uint8_t> state(m, 0);
  std::size_t old = 0;
  const std::size_t n_old = pairs.size();
  for (std::size_t q = 0; q < m; ++q) {
    first[q] = static_cast<std::uint32_t>(keys[q] >> 32);
    second[q] = static_cast<std::uint32_t>(keys[q] & 0xffffffffu);
    while (old < n_old && make_key(pairs.first[old], pairs.second[old]) < keys[q]) ++old;
    if (old < n_old && make_key(pairs.first[old], pairs.second[old]) == keys[q]) {
      xi[q] = pairs.xi[old];
      state[q] = pairs.state[old];
    }
  }
  pairs.first = std::move(first);
  pairs.second = std::move(second);
  pairs.xi = std::move(xi);
  pairs.state = std::move(state);
  pairs.fx.assign(m, 0.0);
  pairs.fy.assign(m, 0.0);
  pairs.ft.assign(m, 0.0);
  index_incidence(n, pairs);
}

// The cell grid of the search: cells at least 2 r_max + skin wide, over [0, lx) × [ylo, yhi).
struct Grid {
  long nx = 0, ny = 0;
  double cw = 0.0, ch = 0.0, ylo = 0.0, rc = 0.0;
  bool usable = false;  // false: box too small for a 4×3 grid (or 4×1 open), or N < 64
  [[nodiscard]] std::size_t cell(double x, double y) const {
    auto cx = static_cast<long>(x / cw);
    auto cy = static_cast<long>((y - ylo) / ch);
    cx = std::clamp(cx, 0L, nx - 1);
    cy = std::clamp(cy, 0L, ny - 1);
    return static_cast<std::size_t>(cy * nx + cx);
  }
};

Grid make_grid(const Particles& p, const Box& box, double skin) {
  Grid g;
  const std::size_t n = p.size();
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  g.rc = 2.0 * rmax + skin;
  double ylo = 0.0, yhi = box.ly;
  if (!box.periodic_y) {
    ylo = std::numeric_limits<double>::max();
    yhi = std::numeric_limits<double>::lowest();
    for (double y : p.y) {
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
    yhi = std::nextafter(yhi, std::numeric_limits<double>::max());
  }
  g.nx = static_cast<long>(std::floor(box.lx / g.rc));
  g.ny = static_cast<long>(std::floor((yhi - ylo) / g.rc));
  g.usable = !(g.nx < 4 || (box.periodic_y ? g.ny < 3 : g.ny < 1) || n < 64);
  if (!g.usable) return g;
  g.cw = box.lx / static_cast<double>(g.nx);
  g.ch = (yhi - ylo) / static_cast<double>(g.ny);
  g.ylo = ylo;
  return g;
}

}  // namespace

void build_pair_list_brute_force(const Particles& p, const Box& box, double skin, PairList& pairs) {
  std::vector<Key> keys;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) consider(p, box, skin, i, j, keys);
  }
  install(keys, n, pairs);
}

void build_pair_list(const Particles& p, const Box& box, double skin, PairList& pairs, NeighborStats& stats,
                     int threads) {
  const std::size_t n = p.size();
  if (n > std::numeric_limits<std::uint32_t>::max() / 4) throw std::invalid_argument("too many particles");
  ++stats.builds;
  const Grid grid = make_grid(p, box, skin);
  if (!grid.usable) {
    stats.used_cells = false;
    build_pair_list_brute_force(p, box, skin, pairs);
    return;
  }
  stats.used_cells = true;
  const long nx = grid.nx, ny = grid.ny;
  const double cw = grid.cw, ch = grid.ch, ylo = grid.ylo, rc = grid.rc;
  const auto ncell = static_cast<std::size_t>(nx * ny);
  std::vector<std::uint32_t> cell_x(n), cell_y(n), start(ncell + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto cx = static_cast<long>(p.x[i] / cw);
    auto cy = static_cast<long>((p.y[i] - ylo) / ch);
    cx = std::clamp(cx, 0L, nx - 1);
    cy = std::clamp(cy, 0L, ny - 1);
    cell_x[i] = static_cast<std::uint32_t>(cx);
    cell_y[i] = static_cast<std::uint32_t>(cy);
    ++start[static_cast<std::size_t>(cy * nx + cx) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      members[fill[static_cast<std::size_t>(cell_y[i]) * static_cast<std::size_t>(nx) + cell_x[i]]++] =
          static_cast<std::uint32_t>(i);
    }
  }
  // Full stencil per particle i, keeping j > i: every pair once, and the keys come out sorted
  // by (i, j) when the particles are visited in index order (threads take contiguous blocks of
  // i and their buffers are concatenated in order), so no global sort is needed.
  const auto wrapc = [nx](long c) {
    if (c < 0) c += nx * ((-c + nx - 1) / nx);  // rare: the offset columns across the boundary
    if (c >= nx) c -= nx * (c / nx);
    return static_cast<std::size_t>(c);
  };
  int nt = 1;
#ifdef _OPENMP
  nt = threads > 0 ? threads : omp_get_max_threads();
#else
  (void)threads;
#endif
  std::vector<std::vector<Key>> buffers(static_cast<std::size_t>(nt));
  const auto ni = static_cast<std::ptrdiff_t>(n);
  const char fork = 0;  // (ThreadSanitizer's view of the team: team_sync.hpp)
  detail::team_fork(&fork);
#pragma omp parallel num_threads(nt)
  {
    detail::team_enter(&fork);
    const int t = detail::team_thread();
    std::vector<Key>& out = buffers[static_cast<std::size_t>(t)];
    out.reserve(static_cast<std::size_t>(4 * n / static_cast<std::size_t>(nt) + 16));
    std::vector<std::uint32_t> mine;
    const double* const px = p.x.data();
    const double* const py = p.y.data();
    const double* const pr = p.radius.data();
    const Group* const pg = p.group.data();
    const std::uint32_t* const cell_start = start.data();
    const std::uint32_t* const cell_members = members.data();
    const auto scan_cell = [&](std::size_t i, std::size_t c) {
      const double xi = px[i], yi = py[i], ri = pr[i];
      const bool fixed_i = pg[i] != Group::free;
      for (auto s = cell_start[c]; s < cell_start[c + 1]; ++s) {
        const std::uint32_t j = cell_members[s];
        if (j <= i || (fixed_i && pg[j] != Group::free)) continue;
        const auto g = minimum_image(box, xi, yi, px[j], py[j]);
        const double r = ri + pr[j] + skin;
        if (g.dx * g.dx + g.dy * g.dy < r * r) mine.push_back(j);
      }
    };
#pragma omp for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < ni; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const long cx = cell_x[i];
      const long cy = cell_y[i];
      mine.clear();
      for (long dy = -1; dy <= 1; ++dy) {
        const long ry = cy + dy;
        if (ry >= 0 && ry < ny) {
          for (long dx = -1; dx <= 1; ++dx) scan_cell(i, static_cast<std::size_t>(ry) * static_cast<std::size_t>(nx) + wrapc(cx + dx));
        } else if (box.periodic_y) {
          // across the sheared boundary: the row above (row 0) is displaced by +shift, the row
          // below (row ny−1) by −shift
          const double off = (ry == ny) ? box.shift : -box.shift;
          const std::size_t row = (ry == ny) ? 0 : static_cast<std::size_t>(ny - 1);
          const auto jlo = static_cast<long>(std::floor((static_cast<double>(cx) * cw - off - rc) / cw));
          const auto jhi = static_cast<long>(std::floor((static_cast<double>(cx + 1) * cw - off + rc) / cw));
          for (long c = jlo; c <= jhi && c - jlo < nx; ++c) scan_cell(i, row * static_cast<std::size_t>(nx) + wrapc(c));
        }
      }
      std::sort(mine.begin(), mine.end());
      for (const std::uint32_t j : mine) out.push_back(make_key(static_cast<std::uint32_t>(i), j));
    }
    detail::team_leave(&fork);
  }
  detail::team_join(&fork);
  std::size_t total = 0;
  for (const auto& b : buffers) total += b.size();
  std::vector<Key> keys = std::move(buffers[0]);
  keys.reserve(total);
  for (std::size_t t = 1; t < buffers.size(); ++t) {
    keys.insert(keys.end(), buffers[t].begin(), buffers[t].end());
    buffers[t] = {};
  }
  install(keys, n, pairs);
}

std::vector<std::uint32_t> cell_order(const Particles& p, const Box& box, double skin) {
  const Grid grid = make_grid(p, box, skin);
  if (!grid.usable) return {};
  const std::size_t n = p.size();
  const auto ncell = static_cast<std::size_t>(grid.nx * grid.ny);
  std::vector<std::uint32_t> cell(n), start(ncell + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = static_cast<std::uint32_t>(grid.cell(p.x[i], p.y[i]));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  for (std::size_t i = 0; i < n; ++i) order[start[cell[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

void renumber_pairs(PairList& pairs, const std::vector<std::uint32_t>& where) {
  const std::size_t m = pairs.size();
  std::vector<Key> keys(m);
  std::vector<std::uint32_t> idx(m);
  for (std::size_t q = 0; q < m; ++q) {
    const std::uint32_t a = where[pairs.first[q]];
    const std::uint32_t b = where[pairs.second[q]];
    keys[q] = a < b ? make_key(a, b) : make_key(b, a);
    idx[q] = static_cast<std::uint32_t>(q);
  }
  std::sort(idx.begin(), idx.end(), [&](std::uint32_t u, std::uint32_t v) { return keys[u] < keys[v]; });
  // the arrays permuted one at a time through one scratch array (no second pair list held)
  std::vector<double> scratch(m);
  const auto permute = [&](std::vector<double>& v, bool odd) {
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t q = idx[k];
      // the force on `first` changes sign where the two swap
      const bool swapped = odd && where[pairs.first[q]] > where[pairs.second[q]];
      scratch[k] = swapped ? -v[q] : v[q];
    }
    v.swap(scratch);
  };
  // ξ, the state and the tangential force are symmetric in the two disks (v_t does not change
  // sign when i and j swap); the force on `first` is odd
  permute(pairs.fx, true);
  permute(pairs.fy, true);
  permute(pairs.ft, false);
  permute(pairs.xi, false);
  scratch = {};
  {
    std::vector<std::uint8_t> state(m);
    for (std::size_t k = 0; k < m; ++k) state[k] = pairs.state[idx[k]];
    pairs.state.swap(state);
  }
  for (std::size_t k = 0; k < m; ++k) {
    const Key key = keys[idx[k]];
    pairs.first[k] = static_cast<std::uint32_t>(key >> 32);
    pairs.second[k] = static_cast<std::uint32_t>(key & 0xffffffffu);
  }
  index_incidence(where.size(), pairs);
}

}  // namespace rheochaos::dem
