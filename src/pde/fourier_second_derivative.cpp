#include "rheochaos/pde/fourier_second_derivative.hpp"

#include <algorithm>
#include <array>
#include <complex>
#include <cstddef>
#include <memory>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {
namespace {

constexpr std::size_t align = numerics::SharedRealFft::alignment;

// Aligned scratch of n real values and n/2 + 1 complex ones, per call.
class TransformScratch {
 public:
  explicit TransformScratch(int n) {
    if (n > inline_nodes) {
      const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(n) +
                                sizeof(std::complex<double>) * static_cast<std::size_t>(n / 2 + 1) + align;
      heap_.reset(static_cast<double*>(::operator new(bytes, std::align_val_t{align})));
      real_ = heap_.get();
      // the spectrum after the real values, rounded up to the alignment
      const std::size_t offset = (static_cast<std::size_t>(n) * sizeof(double) + align - 1) / align * align;
      spectrum_ = reinterpret_cast<std::complex<double>*>(reinterpret_cast<char*>(real_) + offset);
    } else {
      real_ = inline_real_.data();
      spectrum_ = inline_spectrum_.data();
    }
  }
  double* real() { return real_; }
  std::complex<double>* spectrum() { return spectrum_; }

 private:
  static constexpr int inline_nodes = 1024;
  struct AlignedDelete {
    void operator()(double* p) const { ::operator delete(p, std::align_val_t{align}); }
  };
  alignas(align) std::array<double, inline_nodes> inline_real_;  // deliberately uninitialised
  alignas(align) std::array<std::complex<double>, inline_nodes / 2 + 1> inline_spectrum_;
  std::unique_ptr<double, AlignedDelete> heap_;
  double* real_ = nullptr;
  std::complex<double>* spectrum_ = nullptr;
};

int checked(int n) {
  if (n < 1) throw std::invalid_argument("Fourier second derivative on " + std::to_string(n) + " nodes (need >= 1)");
  return n;
}

}  // namespace

FourierSecondDerivative::FourierSecondDerivative(int n, double length)
    : n_(checked(n)), fft_(static_cast<std::size_t>(n)) {
  base::require_positive("L", length);
  symbol_.resize(static_cast<std::size_t>(n / 2 + 1));
  for (int m = 0; m <= n / 2; ++m) {
    const double kappa = 2 * std::numbers::pi * m / length;
    symbol_[static_cast<std::size_t>(m)] = -kappa * kappa / n;
  }
}

void FourierSecondDerivative::apply(const double* x, double* out) const {
  TransformScratch scratch(n_);
  double* real = scratch.real();
  std::complex<double>* spectrum = scratch.spectrum();
  std::copy(x, x + n_, real);
  fft_.forward(real, spectrum);
  for (std::size_t m = 0; m < symbol_.size(); ++m) spectrum[m] *= symbol_[m];
  fft_.inverse(spectrum, real);
  std::copy(real, real + n_, out);
}

}  // namespace rheochaos::pde
