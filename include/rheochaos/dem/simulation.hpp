#pragma once
// Frictional-disk DEM: velocity-Verlet (translation and rotation, LAMMPS nve/sphere ordering:
// the contact forces see the half-step velocities) with Lees–Edwards simple shear or a rigid top
// wall driven by a shear force. A step: one loop over the particles (kick and drift), then one
// pass over the particles in blocks that evaluates the pairs (i, j > i) of a block, adding each
// pair's force to both disks' sums (each disk's sum runs over its pairs in increasing pair
// order), and then gives each complete disk its second half-kick (threads own contiguous ranges
// of particles, split at equal measured work; a pair spanning two ranges is evaluated by both
// threads from the same bits, each adding to its own disk only). run(n) (without a wall drive)
// keeps one team of threads between rebuilds and fuses the next step's kick and drift into the
// pass (one sweep and one barrier per step, the disks' state in the one-line-per-disk
// BodyCache, the boundary disks' lines published into alternating buffers); it gives the same
// result as n × step() bit for bit. The per-pair forces (PairList::fx, fy, ft) are those of the
// last evaluation whenever the simulation is observed (after step(), run(), compute_forces());
// inside run() they are stored on its last step only. Results are bit-identical for any number of
// threads and a restored snapshot continues bit-for-bit. The particles are re-sorted in cell
// order every sort_every steps.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rheochaos/dem/contact_law.hpp"
#include "rheochaos/dem/neighbor_list.hpp"
#include "rheochaos/dem/system.hpp"

namespace rheochaos::dem {

struct SimulationSettings {
  ContactParameters contact;
  double dt = 0.05;     // time step; must resolve the binary contact time (see check_time_step)
  double skin = 0.3;    // Verlet skin
  int threads = 0;      // OpenMP threads for the loops (0: OpenMP default)
  // Re-sort the particles in cell order (memory locality) at construction and at every step
  // number that is a multiple of sort_every (0: never). Sorting permutes the particles (and
  // their pairs, contact history included); the physics is unchanged, the order of the force
  // sums, hence the last bits, are not. Fixed steps keep a resumed run bit-for-bit.
  std::uint64_t sort_every = 500;
};

// Top-wall (stress control) parameters: the wall particles move as one rigid body along x with
// M dV/dt = sigma*lx + Σ f_x(wall particles); frozen particles stay at rest.
struct WallDrive {
  bool enabled = false;
  double sigma = 0.0;   // applied shear stress (force per length along x)
  double mass = 0.0;    // wall mass (0: the sum of the wall particles' masses)
  double velocity = 0.0;
  double displacement = 0.0;
};

// Instantaneous measurements. Pressure tensor P_ab = (1/A)[Σ_i m u_a u_b + Σ_pairs r_ij,a F_ij,b]
// (u the velocity relative to the imposed profile rate*y; F_ij the force on i from j; A the box
// area, for walls the area lx × (y_top − y_bottom) of the free layer); shear stress
// sigma_xy = −P_xy (positive for positive shear rate), pressure p = (P_xx + P_yy)/2.
struct Measurement {
  double time = 0.0;
  double strain = 0.0;
  std::array<double, 4> contact{};  // xx, xy, yx, yy of the contact part of P
  std::array<double, 4> kinetic{};  // xx, xy, yx, yy of the kinetic part
  double sigma_xy = 0.0;
  double pressure = 0.0;
  double coordination = 0.0;        // 2 × contacts / particles (free ones), rattlers included
  double sliding_fraction = 0.0;    // contacts at the Coulomb limit / contacts
  std::uint64_t contacts = 0;
  double kinetic_energy = 0.0;      // translational + rotational (lab frame)
  double elastic_energy = 0.0;      // Σ k_n δ²/2 + k_t ξ²/2 over contacts
  double max_overlap = 0.0;         // largest δ/(r_i + r_j)
};

// Everything needed to continue a run bit-for-bit.
struct Snapshot {
  Particles particles;
  Box box;
  PairList pairs;
  std::vector<double> disp_x, disp_y;
  double shift_since_build = 0.0;  // affine relative motion accumulated since the last build
  double time = 0.0;
  double strain = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t builds = 0;
  WallDrive wall;
};

// The contact loop's per-disk data, one cache line per disk (a pair reads two lines instead of
// eight arrays): a copy of Particles kept current by the simulation, and inside run(n) the
// disks' positions and velocities themselves (Particles updated at each rebuild) (internal).
// `ghost`: inside run(n) on several threads, the slot where the disk's line is published for the
// other threads after each drift (kNoGhost: no other thread reads it).
struct alignas(64) BodyCache {
  static constexpr std::uint32_t kNoGhost = 0xffffffffu;
  double x, y, vx, vy, omega, radius, mass;
  Group group;
  std::uint32_t ghost = kNoGhost;
};

class Simulation {
 public:
  // Validates the settings and the box (disks smaller than the box, dt vs contact time), builds
  // the pair list and evaluates the forces.
  Simulation(Particles particles, Box box, SimulationSettings settings);

  void step();
  void run(std::uint64_t n_steps);

  // Lees–Edwards shear rate. adjust_velocities: add (rate − old rate)·y to the free particles'
  // x velocities, so that the flow profile follows the new rate.
  // recompute_forces: re-evaluate the forces (without advancing the history) for the new
  // image velocities; a feedback loop changing the rate during a run passes false.
  void set_shear_rate(double rate, bool adjust_velocities = false, bool recompute_forces = true);
  // Adds rate*y − <v_x> profile to the free particles' velocities (start of a shear run).
  void impose_shear_profile();
  void set_wall_drive(const WallDrive& wall);
  // The applied stress of the enabled wall drive, from the next step on: O(1), for a
  // time-dependent drive σ₀(t) set before every step (set_wall_drive re-derives the geometry).
  void set_wall_stress(double sigma) { wall_.sigma = sigma; }

  [[nodiscard]] Measurement measure() const;
  [[nodiscard]] const Particles& particles() const { return p_; }
  [[nodiscard]] const Box& box() const { return box_; }
  [[nodiscard]] const PairList& pairs() const { return pairs_; }
  [[nodiscard]] const SimulationSettings& settings() const { return settings_; }
  [[nodiscard]] const WallDrive& wall() const { return wall_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] double strain() const { return strain_; }
  [[nodiscard]] std::uint64_t steps() const { return steps_; }
  [[nodiscard]] std::uint64_t neighbor_builds() const { return stats_.builds; }
  [[nodiscard]] bool uses_cell_list() const { return stats_.used_cells; }

  [[nodiscard]] Snapshot snapshot() const;
  // Restores a snapshot taken with the same settings; continues bit-for-bit.
  void restore(const Snapshot& s);

  // Evaluates forces for the current state without moving and without advancing the contact
  // history (tests, after editing state).
  void compute_forces();
  // Direct access for tests and protocols that edit the state (call compute_forces after).
  Particles& mutable_particles() {
    bodies_valid_ = false;
    return p_;
  }
  void rebuild_neighbors();
  // Sorts the particles in cell order now (as at a sorting step) and returns the permutation
  // (new index k holds the particle that had index order[k]); empty if nothing was sorted
  // (small systems searched without cells). The pair list stays valid (renumbered); forces
  // are not re-evaluated.
  std::vector<std::uint32_t> sort_particles();
  [[nodiscard]] std::uint64_t sorts() const { return sorts_; }

 private:
  void evaluate_forces(bool update_history, bool kick);
  void integrate_first_half();
  void integrate_second_half();
  [[nodiscard]] bool needs_rebuild() const;
  [[nodiscard]] bool sort_due(std::uint64_t step) const;  // is step number `step` a sorting step
  [[nodiscard]] int team_size() const;                     // threads of the parallel loops
  std::uint64_t run_segment(std::uint64_t left);
  void set_wall_geometry_from_state();
  void index_rows();
  void split_ranges();  // splits_ for the team (after index_rows)
  void update_thread_rates(const std::vector<double>& work, const std::vector<double>& seconds);
  void refresh_bodies();

  Particles p_;
  Box box_;
  SimulationSettings settings_;
  PairList pairs_;
  NeighborStats stats_;
  WallDrive wall_;
  std::vector<double> disp_x_, disp_y_;
  double max_disp_ = 0.0;
  double affine_since_build_ = 0.0;
  double pair_reach_ = 0.0;    // largest listed pair separation plus skin (bound for affine motion)
  double wall_gap_ = 0.0;      // walls: distance between the layers' inner faces
  double wall_bottom_ = 0.0;   // walls: inner face of the frozen layer
  double time_ = 0.0;
  double strain_ = 0.0;
  std::uint64_t steps_ = 0;
  double wall_force_ = 0.0;  // Σ f_x on wall particles at the last evaluation
  std::uint64_t sorts_ = 0;
  std::vector<std::uint32_t> rows_;  // pairs with first == i: rows_[i] … rows_[i + 1]
  std::vector<std::ptrdiff_t> splits_;  // thread t owns the particles splits_[t] … splits_[t + 1] (empty: one thread)
  std::vector<double> thread_rate_;     // pairs per second of each thread's passes, smoothed (empty: not measured)
  std::vector<BodyCache> bodies_;  // positions, velocities, radius, mass, group as of the last drift
  bool bodies_valid_ = false;      // false: p_ changed since (refreshed before the next pass)
  std::array<std::vector<BodyCache>, 2> ghosts_;  // run(n) on several threads: the boundary disks' lines, published
};

// Smallest binary contact time of the disks in `p` under `c` (closed form, δ = 0 convention),
// and the check that dt resolves it: throws std::invalid_argument naming dt and t_c if
// dt > t_c / min_steps_per_contact.
// Threads the loops use when SimulationSettings::threads is 0 (OpenMP default; 1 without OpenMP).
[[nodiscard]] int default_thread_count();

[[nodiscard]] double shortest_contact_time(const Particles& p, const ContactParameters& c);
void check_time_step(double dt, double contact_time, double min_steps_per_contact = 10.0);

}  // namespace rheochaos::dem
