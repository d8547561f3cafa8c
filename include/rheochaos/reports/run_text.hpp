#pragma once
// The terminal form of the results of runs and of their analysis: what `rheochaos integrate |
// lyapunov | classify | spectrum | fit gamma` print without --json. Shared with the Python
// module (its objects' repr), so both faces print the same lines.
#include <string>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"
#include "rheochaos/pde/run.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"
#include "rheochaos/reports/spectrum_reports.hpp"

namespace rheochaos::reports {

// "t = 300, <gdot> over the second half = … +- … (150 samples), … steps, … rhs evaluations"
// and, with an output directory, "results written to DIR".
[[nodiscard]] std::string to_text(const recording::RecordedRun& run, const std::string& output_dir);
// One line per exponent, then the averaging time, <tr J> and the Kaplan–Yorke dimension.
[[nodiscard]] std::string to_text(const analysis::LyapunovResult& result);
// The class (with period), λ₁ ± error, the 0–1 test's K, <gdot>, then the notes.
[[nodiscard]] std::string to_text(const analysis::RunClassification& run);
// Header lines (source, sampling, method, dominant frequency, background), then the peak table.
[[nodiscard]] std::string to_text(const analysis::SpectrumReport& report, const analysis::UniformSeries& series,
                                  const analysis::SpectrumSettings& settings, const SeriesSource& source);
[[nodiscard]] std::string to_text(const fit::GammaFit& fit);
[[nodiscard]] std::string to_text(const fit::GammaStatisticsFit& fit);

}  // namespace rheochaos::reports
