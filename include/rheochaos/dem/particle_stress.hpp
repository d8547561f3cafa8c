#pragma once
// The stress disk by disk in a DEM state: the local stress at the particle scale, for drawing
// snapshots like the paper's Video 1 (dem::stress_map coarse-grains the same sums on cells).
//
// Disk i's stress moment is S_i = Σ_contacts ½ r_ij ⊗ F_ij (each of its contacts, with any disk)
// plus, for a free disk, m_i u_i ⊗ u_i (u: the velocity relative to the linear profile of
// profile_rate, as in Simulation::measure). Its stress is S_i over its share of the area,
// a_i = A π r_i² / Σ_free π r_k² (A: the area the free disks live in, gradient_extent × lx),
// so that Σ_free a_i σ_i / A is the stress of one cell of stress_map (the global stress of
// Simulation::measure for a periodic box). σ_xy = −½(S_xy + S_yx)/a_i, p = ½(S_xx + S_yy)/a_i.
// Frozen and wall disks get their contact stresses over the same kind of share.
#include <vector>

#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {

struct ParticleStresses {
  double time = 0.0;
  std::vector<double> x, y, radius;
  std::vector<Group> group;
  std::vector<double> area;  // a_i
  std::vector<double> sigma_xy, pressure;
};

// From a state as checkpointed (its pair forces are those of its last force evaluation).
[[nodiscard]] ParticleStresses particle_stresses(const Snapshot& state);
[[nodiscard]] ParticleStresses particle_stresses(const Simulation& sim);

}  // namespace rheochaos::dem
