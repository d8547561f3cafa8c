#pragma once
// Coarse-grained local fields of a DEM state. Each contact's r_ij ⊗ F_ij is shared half and
// half between the bins of its two particles, each particle's m u ⊗ u goes to its own bin, and
// a bin's stress is its sum over the bin area — so the area-weighted mean over bins is the
// global stress tensor of Simulation::measure().
#include <vector>

#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {

// Where the free disks live across the gradient direction: [0, ly) for a periodic box,
// otherwise from the frozen layer's top face to the wall layer's bottom face (the whole box if
// there are no layers). The kinetic stresses are measured against the linear velocity profile
// of rate profile_rate: the box's shear rate, or the wall's velocity over that gap.
struct GradientExtent {
  double y0, y1;
};
[[nodiscard]] GradientExtent gradient_extent(const Particles& p, const Box& box);
[[nodiscard]] double profile_rate(const Box& box, const WallDrive& wall, const GradientExtent& e);

// Profiles across the gradient direction (bins in y over the box, or over the free layer of
// the walls geometry): σ_xy(y), pressure p(y), fraction of contacts at the Coulomb limit w(y)
// (a contact counts half in each of its particles' bins), mean velocity v_x(y), and
// γ̇(y) = ∂v_x/∂y by central differences (one-sided at the ends).
struct Profiles {
  std::vector<double> y, sigma_xy, pressure, sliding, vx, gamma_dot;
};
[[nodiscard]] Profiles gradient_profiles(const Simulation& sim, int bins);

// A 2D map (row-major, ny rows of nx cells) of σ_xy and p, like the paper's Video 1 frames.
struct StressMap {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, dx = 0.0, dy = 0.0;
  std::vector<double> sigma_xy, pressure;
};
[[nodiscard]] StressMap stress_map(const Simulation& sim, int nx, int ny);

}  // namespace rheochaos::dem
