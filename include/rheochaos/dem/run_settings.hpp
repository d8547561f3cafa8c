#pragma once
// Settings of a DEM run, in the parts a model run has too, each validating itself (throws
// std::invalid_argument with a one-line message naming the value):
//   SystemSettings    the system: a prepared packing (or a given configuration), the contact law
//   a protocol        what is imposed (ShearProtocol, WallsProtocol, FeedbackProtocol, RateScan,
//                     StressScan)
//   NumericsSettings  time step, neighbour skin, threads
//   OutputSchedule    when the run samples, reports fields and offers checkpoints
// Run<Protocol> bundles them with an optional state to resume from (protocol_runs.hpp).
//
// Each protocol has a clock: the |strain| of the run for rate-controlled shear (and its flow
// curve), the time of the run otherwise. fields_every and checkpoint_every count in it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/base/drive.hpp"
#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {

struct SystemSettings {
  PackingSettings packing;               // prepared with prepare_packing unless `configuration` is set
  std::optional<Packing> configuration;  // a given periodic configuration instead (e.g. read from a file)
  ContactParameters contact;

  void validate() const;
  // The periodic packing: the configuration, or prepare_packing(packing) (throws its errors).
  [[nodiscard]] Packing periodic_packing() const;
};

struct NumericsSettings {
  double dt = 0.05;    // must resolve the contact time (Simulation checks t_c/10)
  double skin = 0.3;   // Verlet skin
  int threads = 0;     // OpenMP threads; 0: the OpenMP default. Results do not depend on it.

  void validate() const;
};

// The simulation's settings for this system and numerics.
[[nodiscard]] SimulationSettings simulation_settings(const SystemSettings& system, const NumericsSettings& numerics);
// A warning if dt resolves the shortest contact time with fewer than 30 steps (nullopt if fine).
[[nodiscard]] std::optional<std::string> time_step_warning(const Particles& particles,
                                                           const SimulationSettings& settings);

struct OutputSchedule {
  std::uint64_t sample_every = 20;  // steps between samples (>= 1)
  double fields_every = 0.0;        // clock between field reports (0: none; not for flow curves)
  double checkpoint_every = 0.0;    // clock between checkpoints offered to observers (0: none)

  void validate() const;
};

// Lees–Edwards simple shear at a fixed rate.
struct ShearProtocol {
  double rate = 1e-2;             // non-zero
  double strain = 2.0;            // |strain| of the run; a resume may extend it
  double transient_strain = 0.5;  // discarded before averaging, < strain
  int blocks = 10;                // blocks of the error bars (>= 2)

  void validate() const;
};

// The paper's stress control: frozen rough bottom layer, rigid top layer (make_wall_geometry)
// pushed by σ₀(t)·lx, t the simulation time. Averages over t >= t_end/2.
struct WallsProtocol {
  base::Drive sigma = base::Drive::constant(0.01);
  double t_end = 100.0;    // a resume may extend it
  double layer = 1.5;      // boundary-layer thickness in largest diameters
  double wall_mass = 0.0;  // 0: the mass of the wall's disks
  int blocks = 10;

  void validate() const;
};

// Stress control in a Lees–Edwards cell by rate feedback: every control_every steps
// dγ̇/dt = (σ₀(t) − σ_xy)/feedback_time moves the rate (the velocity profile follows) by one
// Euler step of control_every·dt. The controller has its own clock, so the output's
// sample_every does not change the trajectory. Averages over the second half.
struct FeedbackProtocol {
  base::Drive sigma = base::Drive::constant(0.01);
  double t_end = 100.0;       // simulated time of the run; a resume may extend it
  double feedback_time = 2.0;
  std::uint64_t control_every = 20;  // steps between rate updates (≥ 1; 20 = the default sampling)
  double initial_rate = 1e-3; // at the start of the run
  int blocks = 10;

  void validate() const;
};

// Flow curve at imposed rates, in the given order, each point continuing from the last state.
struct RateScan {
  std::vector<double> rates{1e-3, 3e-3, 1e-2, 3e-2, 1e-1};
  double strain = 1.0;            // per point
  double transient_strain = 0.3;  // per point
  int blocks = 10;

  void validate() const;
  [[nodiscard]] ShearProtocol point(std::size_t k) const;
};

// Flow curve at imposed stresses (rate feedback), in the given order, each point continuing from
// the last state; the second half of each point is averaged.
struct StressScan {
  std::vector<double> sigmas{0.005, 0.01, 0.02};
  double time_per_point = 500.0;
  double feedback_time = 2.0;
  std::uint64_t control_every = 20;  // as FeedbackProtocol's
  double initial_rate = 1e-3;  // at the start of the scan
  int blocks = 10;

  void validate() const;
  [[nodiscard]] FeedbackProtocol point(std::size_t k) const;
};

}  // namespace rheochaos::dem
