#include "rheochaos/reports/fit_reports.hpp"

#include "rheochaos/reports/json_values.hpp"
#include "rheochaos/reports/series_statistics_report.hpp"

namespace rheochaos::reports {
namespace {

void add(nlohmann::json& j, const std::string& name, const fit::Estimate& e) {
  j[name] = number_or_null(e.value);
  j[name + "_err"] = number_or_null(e.error);
}

}  // namespace

nlohmann::json to_json(const fit::FlowCurveFit& fit, const fit::PowerLawFit* law,
                       const std::optional<fit::ModelUnits>& units) {
  nlohmann::json j;
  j["sources"] = fit.sources;
  j["phi"] = numbers(fit.phi);
  std::vector<double> a, a_err;
  std::vector<bool> a_at_bound;
  for (const auto& e : fit.a) {
    a.push_back(e.value);
    a_err.push_back(e.error);
    a_at_bound.push_back(e.at_bound);
  }
  j["a"] = numbers(a);
  j["a_err"] = numbers(a_err);
  j["a_at_bound"] = a_at_bound;
  add(j, "b", fit.b);
  j["b_at_bound"] = fit.b.at_bound;
  add(j, "c", fit.c);
  j["c_at_bound"] = fit.c.at_bound;
  add(j, "sigma_c", fit.sigma_c);
  j["chi2"] = number_or_null(fit.chi2);
  j["chi2_dof"] = number_or_null(fit.chi2_dof);
  j["dof"] = fit.dof;
  j["points"] = fit.points;
  j["errors_given"] = fit.errors_given;
  j["converged"] = fit.converged;
  j["why"] = fit.why;
  j["iterations"] = fit.iterations;
  j["parameter_names"] = fit.parameter_names;
  j["constraints"] = nlohmann::json::array();  // the jammed points: g(sigma) <= 0
  for (const auto& k : fit.constraints) {
    j["constraints"].push_back({{"set", k.set}, {"sigma", k.sigma}, {"g", k.g}, {"active", k.active}});
  }
  j["active_constraints"] = fit.active_constraints;
  j["constraint_tolerance"] = fit.constraint_tolerance;
  const std::size_t p = fit.parameter_names.size();
  j["correlation"] = nlohmann::json::array();
  for (std::size_t i = 0; i < p; ++i) {
    j["correlation"].push_back(numbers({fit.correlation.begin() + static_cast<long>(i * p),
                                        fit.correlation.begin() + static_cast<long>((i + 1) * p)}));
  }
  j["residuals"] = nlohmann::json::array();
  for (const auto& r : fit.residuals) j["residuals"].push_back(numbers(r));
  std::vector<std::string> warnings = fit.warnings;
  if (law) {
    add(j, "law_K", law->amplitude);
    add(j, "phi_eta", law->phi_eta);
    add(j, "beta", law->beta);
    add(j, "phi_c", law->phi_c);
    add(j, "phi_sigma", law->phi_sigma);
    add(j, "a_c", law->a_c);
    j["law_chi2_dof"] = number_or_null(law->chi2_dof);
    j["law_dof"] = law->dof;
    j["law_converged"] = law->converged;
    warnings.insert(warnings.end(), law->warnings.begin(), law->warnings.end());
  }
  if (units) {
    j["stress_unit"] = number_or_null(units->stress);
    j["rate_unit"] = number_or_null(units->rate);
    j["time_unit"] = number_or_null(units->time);
    j["length_unit"] = number_or_null(units->length);
    j["plate_mass_unit"] = number_or_null(units->plate_mass);
    j["density"] = number_or_null(units->density);
    std::vector<double> a_model;
    for (const auto& e : fit.a) a_model.push_back(units->model_a(e.value));
    j["a_model"] = numbers(a_model);
  }
  j["warnings"] = warnings;
  return j;
}

namespace {

// The fields both Γ fits (step response, run statistics) report alike.
template <class GammaFitResult>
nlohmann::json gamma_fit_fields(const GammaFitResult& fit, const std::vector<double>& t, const std::vector<double>& gdot) {
  nlohmann::json j;
  add(j, "gamma", fit.gamma);
  j["gamma_at_bound"] = fit.gamma.at_bound;
  j["gamma_profile_lo"] = number_or_null(fit.profile_lo);
  j["gamma_profile_hi"] = number_or_null(fit.profile_hi);
  j["chi2"] = number_or_null(fit.chi2);
  j["chi2_dof"] = number_or_null(fit.chi2_dof);
  j["dof"] = fit.dof;
  j["converged"] = fit.converged;
  j["why"] = fit.why;
  j["integrations"] = fit.integrations;
  j["t"] = numbers(t);
  j["gdot"] = numbers(gdot);
  j["gdot_model"] = numbers(fit.model_gdot);
  j["warnings"] = fit.warnings;
  return j;
}

}  // namespace

nlohmann::json to_json(const fit::GammaFit& fit, const fit::StepResponseData& data) {
  nlohmann::json j = gamma_fit_fields(fit, data.t, data.gdot);
  j["points"] = fit.points;
  j["errors_given"] = fit.errors_given;
  j["residuals"] = numbers(fit.residuals);
  j["gamma_err_from"] = fit.errors_from == fit::ResidualCorrelation::ar1 ? "ar1" : "independent";
  j["gamma_err_independent"] = number_or_null(fit.gamma_err_independent);
  j["residual_lag1"] = number_or_null(fit.correlation.lag1);
  j["residual_correlation_samples"] = number_or_null(fit.correlation.correlation_samples);
  j["error_variance_ratio"] = number_or_null(fit.correlation.variance_ratio);
  return j;
}

nlohmann::json to_json(const fit::GammaStatisticsFit& fit, const fit::RateSeriesData& data) {
  nlohmann::json j = gamma_fit_fields(fit, data.t, data.gdot);
  j["delta_chi2"] = fit.delta_chi2;
  j["rugged"] = fit.rugged;
  j["smoothed"] = fit.smoothed;
  j["model_variance_ratio"] = number_or_null(fit.model_variance_ratio);
  j["interval_narrowing"] = number_or_null(fit.interval_narrowing);
  nlohmann::json statistics = nlohmann::json::array();
  for (const auto& s : fit.statistics) {
    statistics.push_back({{"name", s.name}, {"data", number_or_null(s.data)}, {"data_err", number_or_null(s.data_err)},
                          {"model", number_or_null(s.model)}, {"model_err", number_or_null(s.model_err)},
                          {"pull", number_or_null(s.pull)}});
  }
  j["statistics"] = statistics;
  j["data_statistics"] = to_json(fit.data_statistics);
  j["omega_min"] = fit.omega_min;
  j["omega_max"] = fit.omega_max > 0.0 ? nlohmann::json(fit.omega_max) : nlohmann::json(nullptr);  // null: Nyquist
  std::vector<double> gamma, chi2;
  for (const auto& p : fit.profile) gamma.push_back(p.gamma), chi2.push_back(p.chi2);
  j["profile_gamma"] = numbers(gamma);
  j["profile_chi2"] = numbers(chi2);
  j["dt"] = number_or_null(fit.dt);
  return j;
}

}  // namespace rheochaos::reports
