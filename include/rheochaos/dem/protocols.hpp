#pragma once
// DEM protocols: a two-disk collision, a seeded polydisperse packing, Lees–Edwards shear at
// fixed rate with block-averaged stresses, a flow curve σ(γ̇), and stress control with a frozen
// rough bottom layer and a rigid top layer driven by σ·lx.
#include <cstdint>
#include <functional>
#include <vector>

#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {

// ---- two-disk head-on collision, simulated with the full DEM machinery ----
struct CollisionSettings {
  ContactParameters contact;
  double radius1 = 0.5, radius2 = 0.5;
  double mass1 = 1.0, mass2 = 1.0;
  double speed = 0.1;          // relative approach speed
  double steps_per_contact = 2000.0;  // dt = t_c(closed form, or 2π/ω0 if overdamped)/this
};
struct CollisionResult {
  double restitution = 0.0;   // −v_n(after)/v_n(before)
  double contact_time = 0.0;  // first touch to separation (δ = 0), interpolated within a step;
                              // with clip_attractive: to the instant F_n reaches 0
  double dt = 0.0;
  double m_eff = 0.0;
};
[[nodiscard]] CollisionResult simulate_collision(const CollisionSettings& s);

// ---- preparation ----
struct PackingSettings {
  std::size_t particles = 1000;
  double phi = 0.8;              // total disk area / box area
  std::uint64_t seed = 1;
  std::vector<double> diameters{0.7, 0.8, 0.9, 1.0};  // equal numbers (i mod size)
  double aspect = 1.0;           // ly / lx
  double max_overlap = 0.01;     // tolerated largest δ/(r_i + r_j) after relaxation
  double skin = 0.3;
};
struct Packing {
  Particles particles;
  Box box;
  double max_overlap = 0.0;      // largest δ/(r_i + r_j) reached
  std::uint64_t iterations = 0;  // FIRE iterations used
};
// Random seeded positions, radii grown in stages to the target φ, each stage relaxed by FIRE on
// the harmonic overlap energy (no friction); particles finally sorted along cells for locality.
// Throws std::invalid_argument if φ is outside (0, 0.9069) or the relaxation leaves overlaps
// above max_overlap (φ beyond what the preparation can reach), naming both numbers.
[[nodiscard]] Packing prepare_packing(const PackingSettings& s);
// Throws std::invalid_argument if two disks of `p` overlap by more than max_overlap (relative),
// naming the pair and the overlap; or if a disk does not fit in the box.
void check_configuration(const Particles& p, const Box& box, double max_overlap);

// ---- rate control ----
struct ShearSettings {
  double rate = 1e-3;
  double strain = 1.0;            // total strain of the run
  double transient_strain = 0.2;  // discarded at the start
  int blocks = 10;                // block averages for the error bars
  std::uint64_t sample_every = 10;  // steps between samples
};
struct ShearResult {
  double sigma_xy = 0.0, sigma_err = 0.0;
  double pressure = 0.0, pressure_err = 0.0;
  double sigma_xy_contact = 0.0;   // contact part only (mean)
  double coordination = 0.0, sliding_fraction = 0.0;
  std::size_t samples = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_s = 0.0;
};
using SampleObserver = std::function<void(const Simulation&, const Measurement&)>;
using ProgressObserver = std::function<void(double fraction)>;
// The samples of a shear run so far and the step reached: what a checkpoint must keep so that
// a restarted run gives the same averages.
struct ShearSamples {
  std::vector<double> sigma, pressure, sigma_contact, coordination, sliding;
  std::uint64_t step = 0;  // steps of this run done (0: not started)
};
struct ShearHooks {
  std::function<void(const Simulation&)> on_step;  // after every step (keep it cheap)
  SampleObserver on_sample;
  ProgressObserver on_progress;
  std::uint64_t checkpoint_every = 0;  // steps; 0: never
  std::function<void(const Simulation&, const ShearSamples&)> on_checkpoint;
};
// Runs `strain` at `rate` (Lees–Edwards) from the simulation's current state. Block average:
// samples after the transient split into `blocks` consecutive blocks; error = std of block
// means / sqrt(blocks). `resume`: continue a run whose simulation was restored from a
// checkpoint taken with these samples (the velocity profile is then not re-imposed).
[[nodiscard]] ShearResult run_shear(Simulation& sim, const ShearSettings& s, const ShearHooks& hooks = {},
                                    ShearSamples* resume = nullptr);

struct FlowCurvePoint {
  double rate = 0.0;
  ShearResult result;
};
// Scans the rates in the given order, each continuing from the previous state.
[[nodiscard]] std::vector<FlowCurvePoint> run_flow_curve(Simulation& sim, const std::vector<double>& rates,
                                                         const ShearSettings& per_rate,
                                                         const ProgressObserver& on_progress = {});

// ---- stress control ----
struct WallSetup {
  double layer = 1.5;  // thickness (in units of the largest diameter) of each boundary layer
};
// Turns a periodic packing into the walls geometry: disks with y < layer become frozen, with
// y > ly − layer the rigid top wall; y is no longer periodic. Velocities zeroed.
[[nodiscard]] Packing make_wall_geometry(const Packing& periodic, const WallSetup& s);
struct StressSample {
  double time = 0.0, gamma_dot = 0.0, wall_velocity = 0.0, wall_displacement = 0.0;
};
struct StressHooks {
  std::function<void(const StressSample&)> on_sample;  // each sample as it is taken
  ProgressObserver on_progress;
  std::function<void(const Simulation&)> on_step;  // after every step (and once at the start)
  std::uint64_t checkpoint_every = 0;               // steps; 0: never
  std::function<void(const Simulation&)> on_checkpoint;
};
// Integrates to t_end with shear force σ·lx on the top wall; γ̇(t) = V_wall/H with H the
// distance between the layers' inner faces. Samples every `sample_every` steps (step counter of
// the simulation, so a resumed run samples at the same steps). resume: the simulation was
// restored from a snapshot of this run (the wall drive is then already set).
[[nodiscard]] std::vector<StressSample> run_stress_control(Simulation& sim, double sigma, double t_end,
                                                           std::uint64_t sample_every, const StressHooks& hooks = {},
                                                           bool resume = false);
[[nodiscard]] double wall_gap(const Particles& p);

// Stress control in a Lees–Edwards cell by feedback on the shear rate (optional protocol):
// every `sample_every` steps σ_xy is measured and dγ̇/dt = (σ − σ_xy)/tau_feedback (σ per unit
// rate change per time: a stiffness of the controller, not a physical wall) moves the rate,
// with the velocity profile following. Returns samples with gamma_dot = γ̇, wall_velocity =
// γ̇·ly (the images' velocity), wall_displacement = accumulated strain·ly; sigma_xy in
// `measured` if given.
[[nodiscard]] std::vector<StressSample> run_stress_feedback(Simulation& sim, double sigma, double t_end,
                                                            double tau_feedback, std::uint64_t sample_every,
                                                            std::vector<double>* measured = nullptr,
                                                            const ProgressObserver& on_progress = {});

}  // namespace rheochaos::dem
