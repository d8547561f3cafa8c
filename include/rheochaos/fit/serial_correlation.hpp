#pragma once
// Least-squares errors for serially correlated residuals — a single run's time series, whose
// noise (a DEM's or an experiment's rate fluctuations) is correlated over many samples. The
// covariance (JᵀJ)⁻¹ assumes independent residuals and understates the error by about the
// square root of the noise's integrated correlation time in samples.
//
// The noise is modelled as a stationary AR(1) process (correlation ρ^|i−j| between samples i
// and j, the sampled Ornstein–Uhlenbeck process): ρ is the normalised residuals' lag-1
// autocorrelation over all n points, corrected for its O(1/n) bias (Kendall: E ρ̂ ≈ ρ − (1 + 3ρ)/n),
// and the parameter's variance is the exact one of least squares under that noise,
// (JᵀJ)⁻¹ Jᵀ R J (JᵀJ)⁻¹ with R_ij = ρ^|i−j|. A Newey–West sandwich with Andrews' bandwidth was
// tried first: at ρ = 0.8, n = 200 its Bartlett taper and J-weighted scores left the pulls of the
// Γ fit 1.23–1.28 wide (the AR(1) form: ≈ 1). Noise with longer memory than AR(1) (several
// time scales) is not covered; its residual autocorrelation beyond lag 1 tells. The lags are
// sample indices: the data are assumed uniformly sampled.
#include <cstddef>
#include <span>

namespace rheochaos::fit {

struct SerialCorrelation {
  double lag1 = 0.0;                // ρ, bias-corrected, clamped to [−0.99, 0.99]
  double correlation_samples = 1.0; // (1 + ρ)/(1 − ρ): the integrated correlation time in samples
  double variance_ratio = 1.0;      // Jᵀ R J / JᵀJ: the factor the independent-noise variance is off by
};

// One parameter: `jacobian` ∂fᵢ/∂x and `residuals` fᵢ at the solution (normalised by the
// data's errors or unit weights; n ≥ 3, equal sizes). The result's variance_ratio multiplies
// the independent-noise variance ((JᵀJ)⁻¹, × χ²/dof for unit weights). Throws
// std::invalid_argument for sizes that disagree, fewer than 3 points or a zero Jacobian.
[[nodiscard]] SerialCorrelation ar1_serial_correlation(std::span<const double> jacobian, std::span<const double> residuals);

}  // namespace rheochaos::fit
