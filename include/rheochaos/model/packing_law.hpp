#pragma once
// The packing-fraction dependence a(φ) of the flow curve. The paper states only the
// characteristic packings it produces (φ_c ≈ 0.795, φ_σ ≈ 0.8003, φ_η ≈ 0.819), not the law,
// so the law is a pluggable component.
#include <memory>
#include <string>
#include <vector>

#include "rheochaos/base/interval.hpp"

namespace rheochaos::model {

using base::Interval;

class PackingLaw {
 public:
  virtual ~PackingLaw() = default;
  // a(φ); throws std::invalid_argument naming φ if it is not finite or outside domain().
  [[nodiscard]] virtual double a(double phi) const = 0;
  [[nodiscard]] virtual Interval domain() const = 0;
  // One line for logs and output-file metadata, e.g. "power law a_c=…, phi_c=…, …".
  [[nodiscard]] virtual std::string description() const = 0;

 protected:
  void require_in_domain(double phi) const;
};

// a(φ) = a_c ((φ_η − φ)/(φ_η − φ_c))^β for φ < φ_η and a = 0 for φ ≥ φ_η (a Bagnold
// coefficient cannot be negative; beyond φ_η the frictionless viscosity has diverged).
// With a_c the critical value of a for the chosen b, c, φ_c is the critical point exactly.
class PowerLawPacking final : public PackingLaw {
 public:
  PowerLawPacking(double a_c, double phi_c, double phi_eta, double beta);

  // β that puts the yield point (a = a_c/√2, independent of b and c) at phi_sigma.
  [[nodiscard]] static double exponent_for_yield_point(double phi_c, double phi_sigma,
                                                       double phi_eta);
  // The package default (an inference, see README): φ_c = 0.795, φ_η = 0.819, β from
  // φ_σ = 0.8003, a_c the critical a for these b, c.
  [[nodiscard]] static PowerLawPacking paper_default(double b = 1.0, double c = 1.0);

  [[nodiscard]] double a(double phi) const override;
  [[nodiscard]] Interval domain() const override { return {0.0, 1.0}; }
  [[nodiscard]] std::string description() const override;

  [[nodiscard]] double critical_a() const { return a_c_; }
  [[nodiscard]] double phi_c() const { return phi_c_; }
  [[nodiscard]] double phi_eta() const { return phi_eta_; }
  [[nodiscard]] double beta() const { return beta_; }

 private:
  double a_c_, phi_c_, phi_eta_, beta_;
};

// a(φ) = a for every φ in [0, 1]: the natural law for a single-φ study or a fitted a at one
// packing. Its characteristic packings exist only if a equals a_c, a_σ or 0 exactly, so a
// phase diagram over φ of a constant law is degenerate (every φ sits in the same regime).
class ConstantPacking final : public PackingLaw {
 public:
  // Throws std::invalid_argument naming a if it is negative or not finite.
  explicit ConstantPacking(double a);

  [[nodiscard]] double a(double phi) const override;
  [[nodiscard]] Interval domain() const override { return {0.0, 1.0}; }
  [[nodiscard]] std::string description() const override;
  [[nodiscard]] double value() const { return a_; }

 private:
  double a_;
};

// a(φ) from a table of (φ, a) pairs (e.g. from fits to particle simulations), interpolated
// monotonically (Steffen's method, GSL): no spurious over- or undershoot between points, so
// the characteristic packings of the table are those of the data. Defined only on the table's
// range.
class TabulatedPacking final : public PackingLaw {
 public:
  TabulatedPacking(std::vector<double> phi, std::vector<double> a);
  ~TabulatedPacking() override;
  TabulatedPacking(const TabulatedPacking&) = delete;
  TabulatedPacking& operator=(const TabulatedPacking&) = delete;

  [[nodiscard]] double a(double phi) const override;
  [[nodiscard]] Interval domain() const override;
  [[nodiscard]] std::string description() const override;
  [[nodiscard]] const std::vector<double>& phi_values() const { return phi_; }
  [[nodiscard]] const std::vector<double>& a_values() const { return a_; }

 private:
  struct Interpolant;
  std::vector<double> phi_, a_;
  std::unique_ptr<Interpolant> interpolant_;
};

}  // namespace rheochaos::model
