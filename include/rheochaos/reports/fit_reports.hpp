#pragma once
// The JSON form of a flow-curve fit: what `rheochaos fit flowcurve --json` prints, DIR/fit.json
// holds and the Python module returns. Lists have one entry per data set, in the order given;
// null where a value is not available.
//
// Fields: sources, phi, a, a_err, a_at_bound; b, b_err, b_at_bound, c, c_err, c_at_bound,
// sigma_c, sigma_c_err; chi2, chi2_dof, dof, points, errors_given, converged, why, iterations,
// parameter_names, correlation (rows), residuals (per data set), warnings; with the a(φ) law:
// law_K, phi_eta, beta, phi_c, phi_sigma, a_c (each with _err), law_chi2_dof, law_dof,
// law_converged; with model units: stress_unit, rate_unit, time_unit, length_unit,
// plate_mass_unit, density, a_model (list).
#include <nlohmann/json.hpp>
#include <optional>

#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"
#include "rheochaos/fit/model_units.hpp"
#include "rheochaos/fit/power_law_fit.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const fit::FlowCurveFit& fit, const fit::PowerLawFit* law,
                                     const std::optional<fit::ModelUnits>& units);

// `rheochaos fit gamma --json`: gamma, gamma_err, gamma_profile_lo, gamma_profile_hi, chi2,
// chi2_dof, dof, points, errors_given, converged, why, integrations, t, gdot, gdot_model,
// residuals, warnings.
[[nodiscard]] nlohmann::json to_json(const fit::GammaFit& fit, const fit::StepResponseData& data);

// `rheochaos fit gamma --from statistics --json`: gamma, gamma_err, gamma_at_bound,
// gamma_profile_lo, gamma_profile_hi, delta_chi2, rugged, smoothed, chi2, chi2_dof, dof, converged,
// why, integrations, statistics (one object per statistic used: name, data, data_err, model, model_err, pull),
// profile_gamma, profile_chi2 (every Γ evaluated), dt, t, gdot, gdot_model, warnings.
[[nodiscard]] nlohmann::json to_json(const fit::GammaStatisticsFit& fit, const fit::RateSeriesData& data);

}  // namespace rheochaos::reports
