#include <fftw3.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>

#include "rheochaos/numerics/fft.hpp"

namespace rheochaos::numerics {
namespace {

// Serialises FFTW's planner (plan creation and destruction) across threads, process-wide; only
// fftw_execute* is thread-safe without it.
void make_planner_thread_safe() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_make_planner_thread_safe(); });
}

unsigned planner_flags(PlannerEffort effort) {
  return effort == PlannerEffort::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
}

template <class T>
struct FftwArray {
  T* data = nullptr;
  explicit FftwArray(std::size_t n) : data(static_cast<T*>(fftw_malloc(sizeof(T) * std::max<std::size_t>(n, 1)))) {
    if (!data) throw std::bad_alloc();
  }
  ~FftwArray() { fftw_free(data); }
  FftwArray(const FftwArray&) = delete;
  FftwArray& operator=(const FftwArray&) = delete;
};

struct FftwPlan {
  fftw_plan plan = nullptr;
  FftwPlan(fftw_plan p, const char* what, std::size_t n) : plan(p) {
    if (!plan) throw std::runtime_error(std::string("FFTW could not plan a ") + what + " of length " + std::to_string(n));
  }
  ~FftwPlan() { fftw_destroy_plan(plan); }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
};

void require_size(const char* what, std::size_t got, std::size_t expected) {
  if (got != expected) {
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(got) + " values, expected " +
                                std::to_string(expected));
  }
}

int checked_length(std::size_t n, std::size_t minimum, const char* what) {
  if (n < minimum || n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument(std::string(what) + " length " + std::to_string(n) + " must be >= " +
                                std::to_string(minimum));
  }
  make_planner_thread_safe();
  return static_cast<int>(n);
}

}  // namespace

// ---- RealFft -------------------------------------------------------------------------------
struct RealFft::Plans {
  std::size_t n;
  int n_int;
  unsigned flags;
  FftwArray<double> real;
  FftwArray<fftw_complex> spectrum;
  FftwPlan forward;
  // Planned on first use: planning costs about as much as a transform at large n, and most
  // users only go forward.
  std::unique_ptr<FftwPlan> inverse;
  Plans(std::size_t size, int size_int, unsigned planner_flags)
      : n(size),
        n_int(size_int),
        flags(planner_flags),
        real(size),
        spectrum(size / 2 + 1),
        forward(fftw_plan_dft_r2c_1d(n_int, real.data, spectrum.data, flags), "real FFT", size) {}
};

RealFft::RealFft(std::size_t n, PlannerEffort effort)
    : plans_(std::make_unique<Plans>(n, checked_length(n, 1, "real FFT"), planner_flags(effort))) {}
RealFft::~RealFft() = default;
RealFft::RealFft(RealFft&&) noexcept = default;
RealFft& RealFft::operator=(RealFft&&) noexcept = default;

std::size_t RealFft::size() const { return plans_->n; }

void RealFft::forward(std::span<const double> x, std::span<std::complex<double>> X) {
  require_size("real FFT input", x.size(), size());
  require_size("real FFT output", X.size(), spectrum_size());
  std::copy(x.begin(), x.end(), plans_->real.data);
  fftw_execute(plans_->forward.plan);
  for (std::size_t k = 0; k < X.size(); ++k) X[k] = {plans_->spectrum.data[k][0], plans_->spectrum.data[k][1]};
}

void RealFft::inverse(std::span<const std::complex<double>> X, std::span<double> x) {
  require_size("inverse real FFT input", X.size(), spectrum_size());
  require_size("inverse real FFT output", x.size(), size());
  if (!plans_->inverse) {  // before the copy: FFTW_MEASURE planning overwrites the arrays
    plans_->inverse = std::make_unique<FftwPlan>(
        fftw_plan_dft_c2r_1d(plans_->n_int, plans_->spectrum.data, plans_->real.data, plans_->flags), "inverse real FFT", size());
  }
  for (std::size_t k = 0; k < X.size(); ++k) {
    plans_->spectrum.data[k][0] = X[k].real();
    plans_->spectrum.data[k][1] = X[k].imag();
  }
  fftw_execute(plans_->inverse->plan);  // c2r overwrites its input: hence the copy above
  std::copy(plans_->real.data, plans_->real.data + size(), x.begin());
}

// ---- SharedRealFft -------------------------------------------------------------------------
struct SharedRealFft::Plans {
  std::size_t n;
  std::unique_ptr<FftwPlan> forward, inverse;
};

namespace {

void require_aligned(const void* p, const char* what) {
  if (reinterpret_cast<std::uintptr_t>(p) % SharedRealFft::alignment != 0) {
    throw std::invalid_argument(std::string(what) + " is not aligned to " + std::to_string(SharedRealFft::alignment) +
                                " bytes");
  }
}

// An array with SharedRealFft's alignment (fftw_malloc aligns only to the SIMD width).
template <class T>
struct AlignedArray {
  T* data;
  explicit AlignedArray(std::size_t n)
      : data(static_cast<T*>(::operator new(sizeof(T) * std::max<std::size_t>(n, 1),
                                            std::align_val_t{SharedRealFft::alignment}))) {}
  ~AlignedArray() { ::operator delete(data, std::align_val_t{SharedRealFft::alignment}); }
  AlignedArray(const AlignedArray&) = delete;
  AlignedArray& operator=(const AlignedArray&) = delete;
};

}  // namespace

SharedRealFft::SharedRealFft(std::size_t n, PlannerEffort effort) : plans_(std::make_unique<Plans>()) {
  const int n_int = checked_length(n, 1, "real FFT");
  plans_->n = n;
  // Planned on arrays of the promised alignment, so that every array with it may be used.
  // FFTW_MEASURE overwrites the arrays while planning: they are scratch.
  AlignedArray<double> real(n);
  AlignedArray<fftw_complex> spectrum(n / 2 + 1);
  const unsigned flags = planner_flags(effort);
  plans_->forward = std::make_unique<FftwPlan>(fftw_plan_dft_r2c_1d(n_int, real.data, spectrum.data, flags),
                                               "real FFT", n);
  plans_->inverse = std::make_unique<FftwPlan>(fftw_plan_dft_c2r_1d(n_int, spectrum.data, real.data, flags),
                                               "inverse real FFT", n);
}
SharedRealFft::~SharedRealFft() = default;
SharedRealFft::SharedRealFft(SharedRealFft&&) noexcept = default;
SharedRealFft& SharedRealFft::operator=(SharedRealFft&&) noexcept = default;

std::size_t SharedRealFft::size() const { return plans_->n; }

void SharedRealFft::forward(const double* x, std::complex<double>* X) const {
  require_aligned(x, "real FFT input");
  require_aligned(X, "real FFT output");
  // r2c leaves its input intact (FFTW guarantees it for out-of-place r2c plans).
  fftw_execute_dft_r2c(plans_->forward->plan, const_cast<double*>(x), reinterpret_cast<fftw_complex*>(X));
}

void SharedRealFft::inverse(std::complex<double>* X, double* x) const {
  require_aligned(X, "inverse real FFT input");
  require_aligned(x, "inverse real FFT output");
  fftw_execute_dft_c2r(plans_->inverse->plan, reinterpret_cast<fftw_complex*>(X), x);
}

// ---- DctI ----------------------------------------------------------------------------------
struct DctI::Plan {
  std::size_t n;
  FftwArray<double> in, out;
  FftwPlan plan;
  Plan(std::size_t size, int n_int, unsigned flags)
      : n(size), in(size), out(size), plan(fftw_plan_r2r_1d(n_int, in.data, out.data, FFTW_REDFT00, flags), "DCT-I", size) {}
};

DctI::DctI(std::size_t n, PlannerEffort effort)
    : plan_(std::make_unique<Plan>(n, checked_length(n, 2, "DCT-I"), planner_flags(effort))) {}
DctI::~DctI() = default;
DctI::DctI(DctI&&) noexcept = default;
DctI& DctI::operator=(DctI&&) noexcept = default;

std::size_t DctI::size() const { return plan_->n; }

void DctI::transform(std::span<const double> in, std::span<double> out) {
  require_size("DCT-I input", in.size(), size());
  require_size("DCT-I output", out.size(), size());
  std::copy(in.begin(), in.end(), plan_->in.data);
  fftw_execute(plan_->plan.plan);
  std::copy(plan_->out.data, plan_->out.data + size(), out.begin());
}

}  // namespace rheochaos::numerics
