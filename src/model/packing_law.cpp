#include "rheochaos/model/packing_law.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::model {

void PackingLaw::require_in_domain(double phi) const {
  base::require_finite("phi", phi);
  const Interval d = domain();
  if (phi < d.lo || phi > d.hi) {
    throw std::invalid_argument("phi = " + base::format_value(phi) + " is outside the a(phi) law's range [" +
                                base::format_value(d.lo) + ", " + base::format_value(d.hi) + "]");
  }
}

// ---- power law ----

PowerLawPacking::PowerLawPacking(double a_c, double phi_c, double phi_eta, double beta)
    : a_c_(a_c), phi_c_(phi_c), phi_eta_(phi_eta), beta_(beta) {
  base::require_positive("a_c", a_c);
  base::require_positive("beta", beta);
  base::require_finite("phi_c", phi_c);
  base::require_finite("phi_eta", phi_eta);
  if (!(phi_c > 0 && phi_c < phi_eta && phi_eta < 1)) {
    throw std::invalid_argument("power law needs 0 < phi_c < phi_eta < 1, got phi_c = " +
                                base::format_value(phi_c) + ", phi_eta = " + base::format_value(phi_eta));
  }
}

double PowerLawPacking::exponent_for_yield_point(double phi_c, double phi_sigma, double phi_eta) {
  if (!(phi_c < phi_sigma && phi_sigma < phi_eta)) {
    throw std::invalid_argument("need phi_c < phi_sigma < phi_eta, got phi_sigma = " +
                                base::format_value(phi_sigma));
  }
  // a_σ/a_c = 1/√2 for every b, c (critical_coefficients.hpp).
  return std::log(yield_to_critical_ratio()) / std::log((phi_eta - phi_sigma) / (phi_eta - phi_c));
}

PowerLawPacking PowerLawPacking::paper_default(double b, double c) {
  constexpr double phi_c = 0.795, phi_sigma = 0.8003, phi_eta = 0.819;
  return {model::critical_a(b, c), phi_c, phi_eta, exponent_for_yield_point(phi_c, phi_sigma, phi_eta)};
}

double PowerLawPacking::a(double phi) const {
  require_in_domain(phi);
  if (phi >= phi_eta_) return 0.0;
  return a_c_ * std::pow((phi_eta_ - phi) / (phi_eta_ - phi_c_), beta_);
}

std::string PowerLawPacking::description() const {
  std::ostringstream out;
  out.precision(17);
  out << "power law a = a_c*((phi_eta-phi)/(phi_eta-phi_c))^beta, a_c=" << a_c_
      << ", phi_c=" << phi_c_ << ", phi_eta=" << phi_eta_ << ", beta=" << beta_;
  return out.str();
}

// ---- constant ----

ConstantPacking::ConstantPacking(double a) : a_(a) {
  base::require_finite("a", a);
  if (a < 0) throw std::invalid_argument("a = " + base::format_value(a) + " must be >= 0");
}

double ConstantPacking::a(double phi) const {
  require_in_domain(phi);
  return a_;
}

std::string ConstantPacking::description() const {
  std::ostringstream out;
  out.precision(17);
  out << "constant a=" << a_;
  return out.str();
}

// ---- table ----

struct TabulatedPacking::Interpolant {
  gsl_interp* handle = nullptr;
  ~Interpolant() { gsl_interp_free(handle); }
};

TabulatedPacking::TabulatedPacking(std::vector<double> phi, std::vector<double> a)
    : phi_(std::move(phi)), a_(std::move(a)), interpolant_(std::make_unique<Interpolant>()) {
  if (phi_.size() != a_.size()) {
    throw std::invalid_argument("a(phi) table has " + std::to_string(phi_.size()) + " phi values but " +
                                std::to_string(a_.size()) + " a values");
  }
  if (phi_.size() < 3) {
    throw std::invalid_argument("a(phi) table needs at least 3 points, got " +
                                std::to_string(phi_.size()));
  }
  for (std::size_t i = 0; i < phi_.size(); ++i) {
    base::require_finite("table phi", phi_[i]);
    base::require_finite("table a", a_[i]);
    if (i > 0 && !(phi_[i] > phi_[i - 1])) {
      throw std::invalid_argument("a(phi) table: phi must increase strictly, but phi = " +
                                  base::format_value(phi_[i]) + " follows " + base::format_value(phi_[i - 1]));
    }
  }
  interpolant_->handle = gsl_interp_alloc(gsl_interp_steffen, phi_.size());
  if (interpolant_->handle == nullptr ||
      gsl_interp_init(interpolant_->handle, phi_.data(), a_.data(), phi_.size()) != GSL_SUCCESS) {
    throw std::runtime_error("GSL could not set up the a(phi) interpolant");
  }
}

TabulatedPacking::~TabulatedPacking() = default;

double TabulatedPacking::a(double phi) const {
  require_in_domain(phi);
  // No accelerator: evaluation stays thread-safe.
  return gsl_interp_eval(interpolant_->handle, phi_.data(), a_.data(), phi, nullptr);
}

Interval TabulatedPacking::domain() const { return {phi_.front(), phi_.back()}; }

std::string TabulatedPacking::description() const {
  std::ostringstream out;
  out << "table of " << phi_.size() << " (phi, a) points on [" << phi_.front() << ", "
      << phi_.back() << "], Steffen monotone interpolation";
  return out.str();
}

}  // namespace rheochaos::model
