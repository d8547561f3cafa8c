#pragma once
// Fast transforms of real data on FFTW 3: the real-to-complex DFT and the DCT-I. Each type owns
// one FFTW plan and its aligned work arrays (RAII; movable, not copyable); FFTW's types stay in
// the .cpp.
//
// Threads: constructing and destroying transforms is thread-safe (the first one calls
// fftw_make_planner_thread_safe, so plans may be made on many threads at once, as a sweep
// does). One object is used by one thread at a time: its work arrays are its own, so give each
// thread its own transform (they are cheap to make with the default planner effort).
#include <complex>
#include <cstddef>
#include <memory>
#include <span>

namespace rheochaos::numerics {

// How hard FFTW's planner looks for a fast algorithm: `estimate` is immediate, `measure` times
// candidate algorithms once per size and process (worth it for transforms reused many times).
enum class PlannerEffort { estimate, measure };

// Forward DFT of n real values, X_k = Σ_j x_j e^{−2πi jk/n} for k = 0 … n/2 (the other half is
// the complex conjugate), and its unnormalised inverse x_j = Σ_{k=0}^{n−1} X_k e^{+2πi jk/n}
// (so inverse(forward(x)) = n x).
class RealFft {
 public:
  explicit RealFft(std::size_t n, PlannerEffort effort = PlannerEffort::estimate);
  ~RealFft();
  RealFft(RealFft&&) noexcept;
  RealFft& operator=(RealFft&&) noexcept;
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] std::size_t spectrum_size() const { return size() / 2 + 1; }

  // x.size() == size(), X.size() == spectrum_size(); throws std::invalid_argument otherwise.
  void forward(std::span<const double> x, std::span<std::complex<double>> X);
  // Imaginary parts of X_0 (and of X_{n/2} for even n) are ignored, as for a real signal. The
  // inverse plan is made on the first call.
  void inverse(std::span<const std::complex<double>> X, std::span<double> x);

 private:
  struct Plans;
  std::unique_ptr<Plans> plans_;
};

// The same r2c/c2r transforms as RealFft, made once and executed on the caller's arrays
// (FFTW's new-array interface): the object is immutable after construction, so any number of
// threads may use one at once, each with its own arrays — what a shared, immutable PDE operator
// needs. Arrays must be aligned to `alignment` bytes (e.g. alignas(SharedRealFft::alignment) or
// aligned operator new); a misaligned array throws std::invalid_argument.
class SharedRealFft {
 public:
  static constexpr std::size_t alignment = 64;

  explicit SharedRealFft(std::size_t n, PlannerEffort effort = PlannerEffort::estimate);
  ~SharedRealFft();
  SharedRealFft(SharedRealFft&&) noexcept;
  SharedRealFft& operator=(SharedRealFft&&) noexcept;
  SharedRealFft(const SharedRealFft&) = delete;
  SharedRealFft& operator=(const SharedRealFft&) = delete;

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] std::size_t spectrum_size() const { return size() / 2 + 1; }

  // X_k = Σ_j x_j e^{−2πi jk/n}, k = 0 … n/2: x has size() values, X spectrum_size(); x is
  // not modified.
  void forward(const double* x, std::complex<double>* X) const;
  // x_j = Σ_{k=0}^{n−1} X_k e^{+2πi jk/n} (Hermitian extension; unnormalised). X is
  // overwritten (FFTW's c2r destroys its input).
  void inverse(std::complex<double>* X, double* x) const;

 private:
  struct Plans;
  std::unique_ptr<Plans> plans_;
};

// DCT-I of n ≥ 2 values (FFTW's REDFT00):
//   Y_k = x_0 + (−1)^k x_{n−1} + 2 Σ_{j=1}^{n−2} x_j cos(π jk/(n−1)),   k = 0 … n−1,
// the real-even DFT of the even extension x_0 … x_{n−1} … x_1 (length 2(n−1)). It is its own
// inverse up to the factor 2(n−1). On Chebyshev–Gauss–Lobatto nodes it maps values to
// Chebyshev coefficients; applied to an autocorrelation c_0 … c_{n−1} it gives its cosine
// transform on ω_k = πk/((n−1)Δt).
class DctI {
 public:
  explicit DctI(std::size_t n, PlannerEffort effort = PlannerEffort::estimate);
  ~DctI();
  DctI(DctI&&) noexcept;
  DctI& operator=(DctI&&) noexcept;
  DctI(const DctI&) = delete;
  DctI& operator=(const DctI&) = delete;

  [[nodiscard]] std::size_t size() const;
  // in.size() == out.size() == size(); in and out may be the same array.
  void transform(std::span<const double> in, std::span<double> out);

 private:
  struct Plan;
  std::unique_ptr<Plan> plan_;
};

}  // namespace rheochaos::numerics
