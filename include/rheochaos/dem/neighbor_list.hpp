#pragma once
// Verlet list with a skin, built from a cell list that knows the Lees–Edwards images (the row
// across the sheared boundary is searched at the offset columns). The contact history of pairs
// that persist is carried over at every rebuild (pairs are keyed by (first, second)).
#include <cstdint>
#include <vector>

#include "rheochaos/dem/system.hpp"

namespace rheochaos::dem {

struct NeighborStats {
  std::uint64_t builds = 0;
  bool used_cells = false;  // false: all-pairs search (box too small for a 3×4 cell grid)
};

// Rebuilds `pairs` for the current positions: pairs with |r_ij| < r_i + r_j + skin, excluding
// pairs of two non-free particles. Keeps ξ/state of pairs present before. O(N); the search is
// parallel over particles (threads: 0 = OpenMP default) and its result independent of threads.
void build_pair_list(const Particles& p, const Box& box, double skin, PairList& pairs,
                     NeighborStats& stats, int threads = 1);

// Spatial (cell) order of the particles: the permutation `order` (new index k holds particle
// order[k]) that sorts them by the search's cells, row by row, stable within a cell. Empty when
// the search uses no cell grid (small systems).
[[nodiscard]] std::vector<std::uint32_t> cell_order(const Particles& p, const Box& box, double skin);

// Renumbers the pairs after the particles were permuted (where[old index] = new index): keys
// (first < second), ξ, state and pair forces are carried (the force on `first` changes sign
// where the two swap), the list is re-sorted and its incidence lists rebuilt.
void renumber_pairs(PairList& pairs, const std::vector<std::uint32_t>& where);

// Reference: all pairs within r_i + r_j + skin by brute force (tests).
void build_pair_list_brute_force(const Particles& p, const Box& box, double skin, PairList& pairs);

}  // namespace rheochaos::dem
