#pragma once
// The periodic spectral (Fourier collocation) second derivative on n uniform nodes of [0, L),
// applied by FFT in O(n log n): x → r2c → multiply by −κ_m², κ_m = 2πm/L (m = 0 … n/2; the
// Nyquist mode of even n once, as a real cosine) → c2r. It equals the dense circulant matrix
// of Discretisation's periodic spectral scheme to rounding.
//
// Immutable after construction (the FFTW plans are made once, here); apply() works in per-call
// scratch (on the stack up to 1024 nodes, else on the heap), so any number of threads may call
// one object at once — a SemiDiscreteSystem shared by a sweep's threads stays shareable.
#include <vector>

#include "rheochaos/numerics/fft.hpp"

namespace rheochaos::pde {

class FourierSecondDerivative {
 public:
  // n ≥ 1 nodes, L > 0 (std::invalid_argument otherwise).
  FourierSecondDerivative(int n, double length);

  [[nodiscard]] int size() const { return n_; }
  // out_j = (∂ᵧ² x)_j for j = 0 … n−1; x and out have size() values and may be the same array.
  void apply(const double* x, double* out) const;

 private:
  int n_;
  numerics::SharedRealFft fft_;
  std::vector<double> symbol_;  // −κ_m²/n, m = 0 … n/2 (the 1/n of the unnormalised inverse folded in)
};

}  // namespace rheochaos::pde
