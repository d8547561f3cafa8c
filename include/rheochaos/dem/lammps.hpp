#pragma once
// Bridge to LAMMPS for large systems: an input deck and a data file for the same disks,
// contact law and Lees–Edwards protocol (reference: Debian's lammps package 20220106, whose lmp
// banner reads "29 Sep 2021 - Update 2": the same stable release), and a reader of
// LAMMPS thermo output so that spectrum and fitting tools take LAMMPS runs too.
//
// Parameter mapping (LAMMPS units lj, atom_style sphere, dimension 2):
//   pair_style gran/hooke/history  Kn = k_n, Kt = k_t, gamma_n = eta_n, gamma_t = eta_t,
//                                   xmu = mu, dampflag = 1  (both use m_eff = m_i m_j/(m_i+m_j)
//                                   and truncate |F_t| at mu |F_n| of the total normal force;
//                                   the attraction at the end of a contact is kept in both)
//   data file density = m / (4/3 π r³)   (read_data computes the mass from the 3D volume even
//                                   in 2D; checked with lmp 20220106), nve/sphere disc → I = m r²/2
//   fix deform xy erate γ̇ remap v flip yes + velocity ramp vx 0..γ̇·ly  ≡ Lees–Edwards shear
//   sigma_xy = −pxy  (LAMMPS pressure tensor; ours is −P_xy, P = (Σ m u u + Σ r F)/A).
// Differences: LAMMPS projects the 3D shear history onto the new tangent plane (its magnitude
// shrinks by the cosine of the rotation) where we keep the 2D scalar; LAMMPS uses
// pxy = Σ r_x F_y where we report the symmetric part (equal on average in steady shear).
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/base/statistics.hpp"
#include "rheochaos/dem/samples.hpp"
#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {

struct LammpsDeckSettings {
  ContactParameters contact;
  double dt = 0.05;
  double skin = 0.3;
  double rate = 1e-3;
  double strain = 1.0;
  std::uint64_t thermo_every = 100;
  std::string data_file = "data.dem";
  std::string title = "rheochaos dem export";
};
struct LammpsExport {
  std::string data;   // the data file's text
  std::string input;  // the input deck's text
  std::uint64_t steps = 0;
};
// Throws std::invalid_argument for settings LAMMPS cannot represent (clip_attractive, walls
// geometry, k_t/eta_t given as 0 are fine).
[[nodiscard]] LammpsExport export_lammps(const Particles& p, const Box& box, const LammpsDeckSettings& s);

// Stress control in the walls geometry (make_wall_geometry): atom types 1 free, 2 frozen
// (fix freeze: at rest, and LAMMPS then uses m_eff = m_free for their contacts, as we do), 3 the
// top wall: fix aveforce σ·lx/N_wall 0 NULL (every wall disk gets the mean x force plus its share
// of σ·lx; equal masses → rigid motion), fix setforce NULL 0 NULL (no motion in y), fix nve (no
// rotation).
// Pairs within the boundary layers are excluded. Thermo: v_gdot = vcm(wall,x)/H, v_vwall and
// v_sigma_imposed (σ(t): constant, or a step to sigma_final at t_change, through an equal-style
// variable of `time` in fix aveforce, so the log is one run).
// Difference: LAMMPS uses m_eff = m_i m_j/(m_i + m_j) for wall–free contacts, we use m_free.
struct LammpsWallSettings {
  ContactParameters contact;
  double dt = 0.05;
  double skin = 0.3;
  double sigma = 0.01;
  double t_end = 100.0;
  std::uint64_t thermo_every = 20;
  std::string data_file = "data.dem";
  std::string title = "rheochaos dem export (stress control)";
  // A stress step (the Γ fit's experiment): sigma until t_change, sigma_final after it.
  std::optional<double> sigma_final{};
  double t_change = 0.0;
};
[[nodiscard]] LammpsExport export_lammps_walls(const Particles& p, const Box& box, const LammpsWallSettings& s);

// Thermo output of a LAMMPS log: the columns of the header line ("Step Time ...") and the rows
// up to "Loop time". All runs of the log are concatenated (a header repeated with the same
// columns continues the table). Throws std::runtime_error if no thermo table is found or a row
// is malformed.
struct ThermoTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::vector<double> column(const std::string& name) const;  // throws if absent
};
[[nodiscard]] ThermoTable read_lammps_thermo(std::istream& log);

// The thermo table as samples of a DEM time series (one per row; NaN where the log lacks the
// quantity): time = Time, step = Step, strain = v_strain, sigma_xy = v_sigma_xy, sigma_xy_contact
// = v_sigma_contact, pressure = (c_ptot[1] + c_ptot[2])/2; gamma_dot = v_gdot, wall_velocity =
// v_vwall and sigma_imposed = v_sigma_imposed for the stress-control deck, else gamma_dot =
// d(v_strain)/dt (central differences, one-sided at the ends). Throws std::invalid_argument if there is no Time column.
[[nodiscard]] std::vector<Sample> thermo_samples(const ThermoTable& table);
// One line saying where each sample field comes from, for the file metadata.
[[nodiscard]] std::string thermo_sample_sources(const ThermoTable& table);

// Which deck wrote the log: stress control (the walls deck: a v_gdot column), rate control
// (the Lees–Edwards deck: v_strain), or neither.
enum class ThermoControl { rate, stress, unknown };
[[nodiscard]] ThermoControl thermo_control(const ThermoTable& table);
// The imposed shear rate of a rate-controlled log: v_strain's change over Time's, first to last
// row (the deck's v_strain is time·rate). Throws std::invalid_argument without Time or
// v_strain, with fewer than two rows, or if v_strain is not linear in Time to 10⁻⁶ of its span
// (runs of one log at different rates: not one point).
[[nodiscard]] double thermo_rate(const ThermoTable& table);

// Block averages of the shear stress (contact part and total) over the rows after `transient`
// (of v_strain, or of Time without it); has_stress is false for logs without v_sigma_contact.
struct ThermoStress {
  bool has_stress = false;
  base::BlockAverage sigma_xy_contact, sigma_xy;
};
[[nodiscard]] ThermoStress thermo_stress(const ThermoTable& table, double transient, int blocks);

}  // namespace rheochaos::dem
