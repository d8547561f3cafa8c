#include "rheochaos/reports/stability_text.hpp"

#include <cstdarg>
#include <cstdio>

namespace rheochaos::reports {
namespace {

[[gnu::format(printf, 2, 3)]] void append(std::string& out, const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out += line;
}

std::string name(auto value) { return std::string(stability::to_string(value)); }

}  // namespace

std::string to_text(const stability::PointAnalysis& a) {
  const auto& q = a.query;
  std::string out;
  append(out, "phi = %.6g, sigma = %.6g, Gamma = %.6g: gdot = %.6g, dgdot/dsigma = %.6g\n", q.phi, q.sigma, a.Gamma,
         a.gdot, a.dgdot_dsigma);
  append(out, "state: %s (regime %s)\n", name(a.state).c_str(), name(a.regime).c_str());
  append(out, "Omega(k = %.6g): hydrodynamic %.10g %+.10gi, relaxational %.10g %+.10gi\n", q.k,
         a.rates.hydrodynamic.real(), a.rates.hydrodynamic.imag(), a.rates.relaxational.real(),
         a.rates.relaxational.imag());
  if (a.k_c > 0) {
    append(out, "flow unstable for k < k_c = %.8g; onset frequency %.8g; critical length (%s) %.8g\n", a.k_c,
           *a.onset_frequency, std::string(model::to_string(q.bc)).c_str(), *a.critical_length);
  } else {
    out += "no unstable band of stationary flow (k_c = 0)\n";
  }
  if (a.lowest_wavenumber) append(out, "lowest allowed wavenumber at L = %.6g: %.8g\n", *q.length, *a.lowest_wavenumber);
  for (const auto& d : a.dispersion) {
    append(out, "%12.6e  %14.6e %14.6e  %14.6e %14.6e\n", d.k, d.rates.hydrodynamic.real(),
           d.rates.hydrodynamic.imag(), d.rates.relaxational.real(), d.rates.relaxational.imag());
  }
  return out;
}

std::string to_text(const stability::FlowCurveTable& t) {
  const auto& fc = t.flow_curve;
  std::string out;
  append(out, "# flow curve at phi = %.6g: a = %.8g, b = %.6g, c = %.6g\n", t.phi, fc.a, fc.b, fc.c);
  const auto describe = [&](const char* what, const std::optional<base::Interval>& i) {
    if (i) {
      append(out, "# %s: %.8g < sigma < %.8g\n", what, i->lo, i->hi);
    } else {
      append(out, "# %s: none\n", what);
    }
  };
  describe("dgdot/dsigma < 0 (flow unstable)", t.bounds.unstable_flow);
  describe("gdot < 0 (jammed state stable)", t.bounds.jammed);
  append(out, "%14s %14s %14s %14s  %s\n", "sigma", "gdot", "gdot0", "dgdot/dsigma", "regime");
  for (const auto& r : t.rows) {
    append(out, "%14.6e %14.6e %14.6e %14.6e  %s\n", r.sigma, r.gdot, r.gdot0, r.dgdot_dsigma, name(r.regime).c_str());
  }
  return out;
}

std::string to_text(const stability::PhaseDiagram& d) {
  const auto& p = d.packings;
  std::string out;
  const auto show = [&](const char* what, const std::optional<double>& v) {
    if (v) {
      append(out, "%-10s = %.6f\n", what, *v);
    } else {
      append(out, "%-10s   not reached in the law's range\n", what);
    }
  };
  show("phi_c", p.phi_c);
  show("phi_sigma", p.phi_sigma);
  show("phi_eta", p.phi_eta);
  append(out, "%-10s = %.6f   (critical point stress, b/6c)\n", "sigma_c", p.sigma_c);
  append(out, "%-10s = %.6f   (yield-point stress at phi_sigma, b/3c)\n", "sigma_y", p.sigma_yield);
  append(out, "%-10s = %.6f,  a_sigma = %.6f = a_c/sqrt(2)\n", "a_c", p.a_c, p.a_sigma);
  return out;
}

}  // namespace rheochaos::reports
