#pragma once
// Contact law of the frictional-disk DEM as small composable parts, evaluated inline inside the
// one contact loop (HOOMD/LAMMPS-GRANULAR habit: one struct per sub-model, one loop).
//
//   normal     F_n = k_n δ − η_n m_eff v_n            (δ overlap, v_n = (v_i − v_j)·n, n from j to i)
//   tangential ξ += v_t dt;  F_t = −k_t ξ − η_t m_eff v_t,  |F_t| ≤ μ |F_n|  (Cundall–Strack),
//              on sliding the spring is rescaled so that the truncated force is what the spring
//              (with its dashpot) gives: ξ = −(F_t + η_t m_eff v_t)/k_t.
//   torque     τ_i = −r_i F_t,  τ_j = −r_j F_t  (2D, z component)
// m_eff = m_i m_j/(m_i + m_j). Units: the paper's (k = η = m = 1 fix force, time and mass).
#include <cmath>

namespace rheochaos::dem {

struct ContactParameters {
  double k_n = 1.0;    // normal spring constant [force/length]
  double eta_n = 1.0;  // normal damping rate [1/time]: dashpot coefficient is eta_n * m_eff
  double k_t = 1.0;    // tangential spring constant
  double eta_t = 1.0;  // tangential damping rate
  double mu = 2.0;     // Coulomb friction coefficient (>= 0)
  // false (default, as LAMMPS gran/hooke/history without limit_damping): the total normal
  // force may become attractive at the end of a contact; the contact ends when δ = 0.
  // true: F_n = max(F_n, 0); the particles then separate force-free once F_n reaches zero.
  bool clip_attractive = false;

  void validate() const;  // throws std::invalid_argument naming the value
};

// Normal spring-dashpot; returns the (signed) normal force magnitude along n on particle i.
struct NormalSpringDashpot {
  double k, eta;
  bool clip;
  [[nodiscard]] inline double force(double overlap, double v_n, double m_eff) const {
    const double f = k * overlap - eta * m_eff * v_n;
    return (clip && f < 0.0) ? 0.0 : f;
  }
};

// Cundall–Strack tangential spring with Coulomb truncation. xi is the contact history (2D:
// one scalar along t = z × n, so it turns with the contact). Returns F_t along t on particle i;
// `sliding` reports whether the Coulomb limit was reached.
struct TangentialCundallStrack {
  double k, eta, mu;
  [[nodiscard]] inline double force(double& xi, double v_t, double m_eff, double f_n, double dt,
                                    bool& sliding) const {
    xi += v_t * dt;
    const double damp = eta * m_eff * v_t;
    double f_t = -k * xi - damp;
    const double limit = mu * std::fabs(f_n);
    sliding = false;
    if (std::fabs(f_t) > limit) {
      f_t = std::copysign(limit, f_t);
      xi = (k > 0.0) ? -(f_t + damp) / k : 0.0;
      sliding = true;
    }
    return f_t;
  }
};

// Closed form of a head-on two-disk collision for this normal law:
//   m_eff δ'' + η m_eff δ' + k δ = 0  →  ω0² = k/m_eff, damping rate γ = η/2,
//   ω = sqrt(ω0² − γ²), contact ends at δ = 0: t_c = π/ω, e = exp(−γ t_c);
//   with clip_attractive the force-free separation starts at F_n = 0:
//   ω t_F = π − atan2(2γω, ω0² − 2γ²), e = exp(−γ t_F)(γ sin ωt_F − ω cos ωt_F)/ω.
// Throws std::invalid_argument if the contact is not underdamped (no rebound in closed form).
struct CollisionPrediction {
  double restitution;
  double contact_time;
};
[[nodiscard]] CollisionPrediction closed_form_collision(double k, double eta, double m_eff,
                                                        bool clip_attractive = false);

}  // namespace rheochaos::dem
