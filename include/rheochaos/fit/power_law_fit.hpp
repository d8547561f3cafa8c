#pragma once
// The law a(φ) = K (φ_η − φ)^β (0 beyond φ_η) — the package's PowerLawPacking — fitted to the
// per-φ values of a from a flow-curve fit, with their full covariance (generalised least
// squares: the a's of one joint fit are correlated through the shared b, c), and the packings
// it implies with errors propagated from the law and from (b, c), their correlation with the
// a's included:
//   φ_c = φ_η − (a_c/K)^{1/β},  a_c = (4/3) b √(b/6c)   (the critical point)
//   φ_σ = φ_η − (a_σ/K)^{1/β},  a_σ = a_c/√2              (the yield point)
// Which data define the law matters: per-φ a from small systems' s-shaped flow curves and from
// large systems' time-averaged flow are different measurements; the fit takes what it is given.
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_fit.hpp"

namespace rheochaos::fit {

struct PowerLawFit {
  Estimate amplitude;  // K, in the data's units of a per (packing fraction)^β
  Estimate phi_eta;    // where a reaches 0
  Estimate beta;       // exponent
  Estimate phi_c;      // where a = a_c(b, c)
  Estimate phi_sigma;  // where a = a_σ(b, c)
  Estimate a_c;        // critical a of the fitted (b, c)
  std::vector<double> covariance;  // of (ln K, φ_η, β), row-major 3 × 3
  std::vector<double> residuals;   // whitened (L⁻¹(a − a(φ)), C = LLᵀ), one per φ
  double chi2 = 0.0;
  std::size_t dof = 0;
  double chi2_dof = 0.0;  // NaN for dof = 0
  bool converged = false;
  std::string why;
  std::vector<std::string> warnings;  // e.g. φ_c extrapolated outside the data's φ range

  // a(φ) of the fitted law.
  [[nodiscard]] double a(double phi) const;
};

// Needs at least 3 data sets with distinct, known φ and at least two with a > 0. Throws
// std::invalid_argument naming what is missing.
[[nodiscard]] PowerLawFit fit_power_law(const FlowCurveFit& flow, const LeastSquaresSettings& settings = {});

}  // namespace rheochaos::fit
