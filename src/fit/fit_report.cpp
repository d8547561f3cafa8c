#include "rheochaos/fit/fit_report.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/model/critical_coefficients.hpp"

namespace rheochaos::fit {
namespace {

std::string number(double v, int digits = 6) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string plus_minus(const Estimate& e) {
  return number(e.value) + " ± " + number(e.error, 2) + (e.at_bound ? " (at its bound)" : "");
}

}  // namespace

std::string report_text(const FlowCurveFit& fit, const PowerLawFit* law, const std::optional<ModelUnits>& units) {
  std::string t = "flow-curve fit of " + std::to_string(fit.a.size()) + " data set(s), " + std::to_string(fit.points) +
                  " points, " + (fit.errors_given ? "weighted by the data's errors" : "unit weights (errors from the scatter)") +
                  ": " + (fit.converged ? "converged" : "NOT converged") + " (" + fit.why + "), chi2/dof = " +
                  number(fit.chi2_dof, 4) + " (dof " + std::to_string(fit.dof) + ")\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-10s %-28s %s\n", "phi", "a", "data");
  t += line;
  for (std::size_t i = 0; i < fit.a.size(); ++i) {
    std::snprintf(line, sizeof line, "  %-10s %-28s %s\n", number(fit.phi[i]).c_str(), plus_minus(fit.a[i]).c_str(),
                  fit.sources[i].c_str());
    t += line;
  }
  t += "  b = " + plus_minus(fit.b) + ", c = " + plus_minus(fit.c) + ", sigma_c = b/6c = " + plus_minus(fit.sigma_c) + "\n";
  if (!fit.constraints.empty()) {
    t += "  jammed points (constraints g(sigma) <= 0, tolerance " + number(fit.constraint_tolerance, 3) + "): " +
         std::to_string(fit.constraints.size()) + ", active " + std::to_string(fit.active_constraints) + "\n";
    for (const auto& k : fit.constraints) {
      t += "    phi " + number(fit.phi[k.set]) + ", sigma " + number(k.sigma) + ": g = " + number(k.g, 3) +
           (k.active ? " (active)" : "") + "\n";
    }
  }
  if (law) {
    t += "a(phi) = K (phi_eta - phi)^beta: phi_eta = " + plus_minus(law->phi_eta) + ", beta = " + plus_minus(law->beta) +
         ", K = " + plus_minus(law->amplitude) + ", chi2/dof = " + number(law->chi2_dof, 4) + "\n";
    t += "  phi_c = " + plus_minus(law->phi_c) + ", phi_sigma = " + plus_minus(law->phi_sigma) + " (a_c = " +
         plus_minus(law->a_c) + ")\n";
  }
  if (units) {
    t += "model units (b = c = 1): stress " + number(units->stress) + ", rate " + number(units->rate) + ", time " +
         number(units->time);
    if (units->density) t += ", length " + number(units->length) + ", plate mass " + number(units->plate_mass);
    t += " (data units)\n";
  }
  for (const auto& w : fit.warnings) t += "warning: " + w + "\n";
  if (law) {
    for (const auto& w : law->warnings) t += "warning: " + w + "\n";
  }
  return t;
}

std::string model_file_text(const FlowCurveFit& fit, const PowerLawFit* law, const ModelUnits& units,
                            const std::vector<std::string>& header) {
  if (!fit.valid_model()) {
    throw std::invalid_argument("the fit defines no valid model (" +
                                (fit.converged ? std::string("c at its bound 0") : "not converged: " + fit.why) + ")");
  }
  std::string t;
  for (const auto& h : header) t += "# " + h + "\n";
  t += "# Model units (b = c = 1) in the data's units: stress S = b/c = " + base::format_value(units.stress) +
       ", rate R = b^2/c = " + base::format_value(units.rate) + ", time 1/R = " + base::format_value(units.time);
  if (units.density) {
    t += ",\n# length sqrt(S/rho)/R = " + base::format_value(units.length) + " and plate mass per area rho*length = " +
         base::format_value(units.plate_mass) + " for the density rho = " + base::format_value(*units.density);
  } else {
    t += "\n# (length and plate-mass units need the data's mass density)";
  }
  t += "\n# Fitted in data units: b = " + base::format_value(fit.b.value) + " +- " + base::format_value(fit.b.error) +
       ", c = " + base::format_value(fit.c.value) + " +- " + base::format_value(fit.c.error) + "\n[model]\nb = 1.0\nc = 1.0\n";
  if (law) {
    const double phi_c = law->phi_c.value;
    if (!(phi_c > 0.0 && phi_c < law->phi_eta.value && law->phi_eta.value < 1.0)) {
      throw std::invalid_argument("the fitted a(phi) law has phi_c = " + base::format_value(phi_c) + ", phi_eta = " +
                                  base::format_value(law->phi_eta.value) + ": not 0 < phi_c < phi_eta < 1");
    }
    t += "# a(phi) = a_c ((phi_eta - phi)/(phi_eta - phi_c))^beta, fitted to " + std::to_string(fit.a.size()) +
         " packings; phi_c = " + base::format_value(phi_c) + " +- " + base::format_value(law->phi_c.error) +
         ", phi_eta +- " + base::format_value(law->phi_eta.error) + ", beta +- " + base::format_value(law->beta.error) +
         "\nlaw = \"power\"\na_c = " + base::format_value(model::critical_a(1.0, 1.0)) + "\nphi_c = " +
         base::format_value(phi_c) + "\nphi_eta = " + base::format_value(law->phi_eta.value) + "\nbeta = " +
         base::format_value(law->beta.value) + "\n";
  } else if (fit.a.size() == 1) {
    t += "# a = " + base::format_value(fit.a[0].value) + " +- " + base::format_value(fit.a[0].error) + " in data units\n";
    t += "law = \"constant\"\na = " + base::format_value(units.model_a(fit.a[0].value)) + "\n";
  } else {
    throw std::invalid_argument("a model file needs one data set (a constant a) or the a(phi) power law (at least "
                                "3 packings); got " + std::to_string(fit.a.size()) + " data sets without a law");
  }
  return t;
}

}  // namespace rheochaos::fit
