#pragma once
// Lyapunov exponents from the tangent-linear equations with periodic QR re-orthonormalisation
// (Benettin et al. 1980; Shimada & Nagashima 1979).
//
// The state u and K tangent vectors V = [v₁ … v_K] are integrated together (u̇ = f, V̇ = J V,
// with the system's analytic Jacobian) by CVODE; every τ (the QR interval) V = QR, V ← Q, and
// log R_ii / τ is one sample of the i-th local growth rate. Then
//
//   λᵢ = Σ log R_ii / T       (T: the averaging time, a whole number of intervals),
//   error of λᵢ: batch means — the samples in `blocks` consecutive blocks of equal length,
//                (sample std of the block means)/√blocks (base::block_average).
//
// First a transient of the given length is integrated and discarded (the state reaches its
// attractor, the vectors align with the leading directions); with qr_interval = 0, τ is chosen
// there from the transient estimates so that R's dynamic range per interval, e^{τ·max(|λ₁|,
// |λ_K|, λ₁ − λ_K)}, is about max_growth (small enough that the K-th direction is not lost to
// the integration error of the first). The run stops when every exponent's error is at most
// max(relative_tolerance·|λᵢ|, absolute_tolerance) — tested once there are at least
// blocks × min_intervals_per_block samples and min_time has elapsed — or at max_time.
//
// The same run integrates ∫ tr J dt: its time average over the averaging window equals Σλ of the
// full spectrum (K = size) exactly (Liouville), a check independent of convergence.
//
// Errors: std::invalid_argument for bad settings (the message names the value, e.g. more
// exponents than the system has), std::runtime_error naming the time when the integration fails.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rheochaos/analysis/dynamical_system.hpp"
#include "rheochaos/ode/settings.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::analysis {

struct LyapunovSettings {
  int exponents = 1;                  // K, the K largest exponents: 1 ≤ K ≤ system size
  double transient = 100.0;           // integrated first and discarded, ≥ 0
  double max_time = 10000.0;          // averaging time at most, > 0
  double min_time = 0.0;              // averaging time at least before the tolerance may stop, ≥ 0
  double relative_tolerance = 0.05;   // stop when every error ≤ max(rel·|λᵢ|, abs) …
  double absolute_tolerance = 0.005;  // … (both 0: always run to max_time)
  int blocks = 16;                    // batch means, ≥ 2
  int min_intervals_per_block = 4;    // ≥ 1
  double qr_interval = 0.0;           // τ; 0: chosen during the transient (needs transient > 0)
  double max_qr_interval = 5.0;       // bounds of the automatic τ
  double min_qr_interval = 1e-4;
  double max_growth = 1e4;            // automatic τ: target dynamic range of R per interval, > 1
  std::uint64_t seed = 1;             // random initial tangent vectors (then orthonormalised)
  double sample_interval = 0.0;       // > 0: the StateSampler sees the state every this, ≥ 0
  // Integration of the augmented system (state, tangent vectors and ∫ tr J), all components
  // under the same tolerances. max_steps counts per QR interval.
  ode::IntegratorSettings integrator = default_integrator();

  [[nodiscard]] static ode::IntegratorSettings default_integrator();
  // Throws std::invalid_argument naming the offending value; size: the system's.
  void validate(int size, const std::string& system_name) const;
};

// After every QR interval.
struct LyapunovProgress {
  double t = 0.0;
  bool transient = false;
  double t_average = 0.0;      // time averaged so far (0 in the transient)
  double qr_interval = 0.0;
  std::vector<double> lambda;      // running estimates (transient: over the transient so far)
  std::vector<double> lambda_err;  // latest error estimates (NaN until there are enough samples)
};
using LyapunovObserver = std::function<void(const LyapunovProgress&)>;
// The state u (system size values) at t = t_a + k·sample_interval, k = 1, 2, …, t_a the start of
// the averaging window (for a time series of the same trajectory, e.g. a classification).
using StateSampler = std::function<void(double t, std::span<const double> u)>;

struct LyapunovResult {
  std::string system;
  std::vector<double> lambda;      // largest first (finite-time averages sorted)
  std::vector<double> lambda_err;  // batch-means errors; NaN when they cannot be estimated …
  std::optional<std::string> lambda_err_why;  // … and then why
  std::optional<double> kaplan_yorke;         // see kaplan_yorke_dimension
  std::optional<std::string> kaplan_yorke_why;
  double t_transient = 0.0;    // discarded
  double t_average = 0.0;      // averaged over
  double t_end = 0.0;          // time reached
  double qr_interval = 0.0;    // τ used in the averaging
  long intervals = 0;          // samples per exponent
  int blocks = 0;
  double trace_average = 0.0;  // time average of tr J over the averaging window
  bool converged = false;      // the tolerance was met (else max_time or the stop flag ended it)
  bool stopped = false;        // the stop flag ended the run
  std::vector<double> final_state;
  ode::Statistics statistics;
};

// The Kaplan–Yorke (Lyapunov) dimension j + (λ₁+…+λⱼ)/|λⱼ₊₁|, j the largest index with
// λ₁+…+λⱼ ≥ 0 (exponents sorted, largest first); 0 if λ₁ < 0. Empty if every partial sum of the
// given exponents is ≥ 0 but the system has more (size > lambda.size()): more are needed; size if
// the whole spectrum sums to ≥ 0.
[[nodiscard]] std::optional<double> kaplan_yorke_dimension(std::span<const double> lambda, int size);

// Starts at (t0, u0). `observer` and `stop` may be empty/null; `stop` is polled after every QR
// interval and ends the run cleanly there (stopped = true, estimates so far).
[[nodiscard]] LyapunovResult lyapunov_spectrum(const DynamicalSystem& system, double t0,
                                               std::span<const double> u0, const LyapunovSettings& settings,
                                               const LyapunovObserver& observer = {},
                                               const std::atomic<bool>* stop = nullptr,
                                               const StateSampler& sampler = {});

// The σ–w model of a run: its system, initial state (perturbed as the run says) and start time;
// the integrator's tolerances, step and order limits and kernels from run.solver (its linear
// solver choice does not apply: the tangent system has its own), stop times at the drive's
// breakpoints. The analysis follows the odd extension of the flow curve (negative_stress =
// reject is not enforced). run.output is not used.
[[nodiscard]] LyapunovResult lyapunov_spectrum(const pde::Run& run, const LyapunovSettings& settings,
                                               const LyapunovObserver& observer = {},
                                               const std::atomic<bool>* stop = nullptr,
                                               const StateSampler& sampler = {});
// The settings lyapunov_spectrum(run, …) uses: `settings` with run.solver's tolerances, limits
// and kernels and the drive's breakpoints.
[[nodiscard]] LyapunovSettings model_settings(const pde::Run& run, const pde::SemiDiscreteSystem& system,
                                              const LyapunovSettings& settings);

}  // namespace rheochaos::analysis
