#pragma once
// The 0–1 test for chaos (Gottwald & Melbourne 2004; implementation of their 2009 paper, "On
// the implementation of the 0–1 test for chaos", SIAM J. Appl. Dyn. Syst. 8, 129): from a
// scalar series φ(j), j = 1…N, the translation variables
//
//   p_c(n) = Σ_{j≤n} φ(j) cos(jc),   q_c(n) = Σ_{j≤n} φ(j) sin(jc),
//
// are bounded for regular (periodic, quasi-periodic) dynamics and diffuse for chaotic ones. With
// the mean square displacement M_c(n) = ⟨(p_c(j+n) − p_c(j))² + (q_c(j+n) − q_c(j))²⟩_j,
// n ≤ n_cut = N/10, less its oscillatory part V_osc = ⟨φ⟩² (1 − cos nc)/(1 − cos c), K_c is the
// correlation coefficient of (n, D_c(n)), and K = median of K_c over random c ∈ (π/5, 4π/5)
// (away from resonances). K ≈ 0: regular; K ≈ 1: chaotic.
//
// The series must not be oversampled (many samples per oscillation make every flow look
// regular): sample at a fraction of the dominant period, not at the integrator's resolution.
#include <cstdint>
#include <span>
#include <vector>

namespace rheochaos::analysis {

struct ZeroOneSettings {
  int frequencies = 100;        // number of random c values, ≥ 1
  double cut_fraction = 0.1;    // n_cut = cut_fraction · N, in (0, 0.5]
  std::uint64_t seed = 1;       // of the c values
  void validate() const;
};

struct ZeroOneResult {
  double K = 0.0;                 // median of K_c
  double K_low = 0.0, K_high = 0.0;  // quartiles of K_c (their spread)
  std::vector<double> K_c;        // per c, in the order drawn
};

// Throws std::invalid_argument for fewer than 100 samples or a non-finite value.
[[nodiscard]] ZeroOneResult zero_one_test(std::span<const double> series, const ZeroOneSettings& settings = {});

}  // namespace rheochaos::analysis
