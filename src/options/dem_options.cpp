#include "rheochaos/options/dem_options.hpp"

namespace rheochaos::options {
namespace {

void add_contact_options(OptionTable& t, DemRequest& r, bool with_mu) {
  t.number("k", r.k, "Spring constant k (normal and tangential)");
  t.number("eta", r.eta, "Damping rate eta (dashpot eta*m_eff, normal and tangential)");
  if (with_mu) t.number("mu", r.system.contact.mu, "Coulomb friction coefficient");
  t.flag("clip-attractive", r.system.contact.clip_attractive, "Clip the total normal force at 0");
}

void add_system_options(OptionTable& t, DemRequest& r) {
  add_contact_options(t, r, true);
  auto& packing = r.system.packing;
  t.integer("particles", packing.particles, "Number of disks (diameters 0.7, 0.8, 0.9, 1 in equal numbers)");
  t.number("phi", packing.phi, "Packing fraction (disk area / box area)");
  t.integer("seed", packing.seed, "Seed of the random packing");
  t.number("dt", r.numerics.dt, "Time step (must resolve the contact time, t_c = 2.37 for k = eta = 1)");
  t.number("skin", r.numerics.skin, "Verlet-list skin");
  t.integer("threads", r.numerics.threads, "OpenMP threads (0: all cores; results do not depend on it)");
  t.text("input", r.input, "Start from this configuration ('lx ly', then 'x y radius' per line)");
}

// Checkpoints, fields and maps only for single runs.
void add_run_options(OptionTable& t, DemRequest& r, const std::string& clock, bool single_run) {
  add_system_options(t, r);
  t.integer("sample-every", r.output.sample_every, "Steps between samples (time-series rows)");
  t.integer("blocks", r.blocks, "Blocks for the error bars");
  t.flag("resume", r.resume, "Continue the run in --output DIR from its checkpoint (bit-for-bit)");
  t.flag("force", r.force, "Start over in an --output DIR that already holds a run");
  t.number("stop-after", r.stop_after, "Testing: stop as on SIGINT after this many " + (single_run ? clock : "points"))
      .shown_default.clear();
  if (!single_run) return;
  t.number("checkpoint-" + clock, r.output.checkpoint_every, "Write DIR/checkpoint.h5 every this much " + clock);
  t.number("fields-every", r.output.fields_every, "Write y-profiles to DIR/fields.h5 every this much " + clock);
  t.integer("field-bins", r.field_bins, "Bins across the gap for the profiles");
  t.integer("map-cells", r.map_cells, "Also 2D stress maps (N x N cells) in DIR/stress_maps.h5 at the field times");
}

}  // namespace

DemRequest::DemRequest() {
  system.packing.particles = 2000;
  feedback.feedback_time = 0.0;
  stresses.sigmas.clear();
}

dem::ContactParameters DemRequest::contact() const {
  auto c = system.contact;
  c.k_n = c.k_t = k;
  c.eta_n = c.eta_t = eta;
  return c;
}

dem::WallsProtocol DemRequest::walls_protocol() const {
  auto p = walls;
  p.sigma = drive;
  p.sigma.kind = base::parse_drive_kind(drive_kind);
  return p;
}

dem::FeedbackProtocol DemRequest::feedback_protocol() const {
  auto p = feedback;
  p.sigma = drive;
  p.sigma.kind = base::parse_drive_kind(drive_kind);
  p.t_end = walls.t_end;
  return p;
}

recording::DemOutputSettings DemRequest::output_settings(const std::filesystem::path& directory,
                                                         const std::string& command) const {
  recording::DemOutputSettings out{directory, resume, field_bins, map_cells, {{"command", "dem " + command}}};
  out.force = force;
  if (!input.empty()) out.metadata.emplace_back("input", input);
  return out;
}

void add_collide_options(OptionTable& t, DemRequest& r) {
  add_contact_options(t, r, false);
  t.number("speed", r.collision.speed, "Approach speed");
  t.number("steps-per-contact", r.collision.steps_per_contact, "Time steps per contact time");
}

void add_shear_options(OptionTable& t, DemRequest& r) {
  add_run_options(t, r, "strain", true);
  t.number("rate", r.shear.rate, "Shear rate");
  t.number("strain", r.shear.strain, "Total strain (a --resume may extend it)");
  t.number("transient", r.shear.transient_strain, "Strain discarded before averaging");
}

void add_flow_curve_scan_options(OptionTable& t, DemRequest& r) {
  add_run_options(t, r, "strain", false);
  t.numbers("rates", r.rates.rates, "Shear rates, scanned in this order, each continuing the last");
  t.number("strain", r.rates.strain, "Strain per rate");
  t.number("transient", r.rates.transient_strain, "Strain discarded per rate");
  t.numbers("sigmas", r.stresses.sigmas, "Scan these stresses instead (rate feedback)");
  t.number("feedback-time", r.stresses.feedback_time, "Stress scan: d(rate)/dt = (sigma - sigma_xy)/this");
  t.integer("control-every", r.stresses.control_every, "Stress scan: steps between rate updates (not --sample-every)");
  t.number("time-per-point", r.stresses.time_per_point, "Stress scan: time per stress (second half averaged)");
  t.number("initial-rate", r.stresses.initial_rate, "Stress scan: rate at the start");
}

void add_stress_options(OptionTable& t, DemRequest& r) {
  add_run_options(t, r, "time", true);
  auto& d = r.drive;
  t.number("sigma", d.value, "Applied shear stress (before a change; the mean of an oscillation)");
  t.text("drive", r.drive_kind, "sigma(t): constant|step|ramp|oscillation");
  t.number("sigma-final", d.final_value, "Step/ramp: stress after the change");
  t.number("t-change", d.t_change, "Step/ramp/oscillation: time of the change");
  t.number("ramp-duration", d.duration, "Ramp: duration of one leg");
  t.integer("cycles", d.cycles, "Ramp: up-and-down cycles (0: one way)");
  t.number("amplitude", d.amplitude, "Oscillation: amplitude");
  t.number("angular-frequency", d.angular_frequency, "Oscillation: angular frequency");
  t.number("t-end", r.walls.t_end, "Simulated time (a --resume may extend it)");
  t.number("layer", r.walls.layer, "Boundary-layer thickness in largest diameters");
  t.number("wall-mass", r.walls.wall_mass, "Top-wall mass (0: its disks' mass)");
  t.number("feedback-time", r.feedback.feedback_time,
           "> 0: instead of walls a Lees-Edwards cell, d(rate)/dt = (sigma - sigma_xy)/this");
  t.number("initial-rate", r.feedback.initial_rate, "Feedback: rate at the start");
  t.integer("control-every", r.feedback.control_every, "Feedback: steps between rate updates (not --sample-every)");
}

void add_export_lammps_options(OptionTable& t, DemRequest& r) {
  add_system_options(t, r);
  auto& l = r.lammps;
  t.number("rate", l.rate, "Shear rate");
  t.number("strain", l.strain, "Total strain");
  t.integer("thermo-every", l.thermo_every, "Steps between thermo rows");
  t.number("sigma", l.sigma, "Instead: the stress-control deck (walls) at this shear stress");
  t.number("t-end", l.t_end, "Stress control: simulated time");
  t.number("sigma-final", l.sigma_final, "Stress control: a stress step to this at --t-change");
  t.number("t-change", l.t_change, "Stress control: time of the step");
  t.number("layer", l.layer, "Stress control: boundary-layer thickness in largest diameters");
}

void add_lammps_thermo_options(OptionTable& t, DemRequest& r) {
  t.positional("log", r.log, "LAMMPS log file");
  t.number("transient", r.transient, "Strain (or time without v_strain) discarded before averaging");
  t.integer("blocks", r.blocks, "Blocks for the error bar");
}

}  // namespace rheochaos::options
