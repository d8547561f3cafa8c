#pragma once
// The files of `rheochaos spectrum --output DIR` (created if needed): spectrum.csv (omega, c,
// density at full resolution) and spectrum_log.csv (log-binned: omega, c, density, count), each
// with the provenance, the source, the sampling and the headline results as metadata lines.
#include <filesystem>

#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"

namespace rheochaos::recording {

void write_spectrum_files(const std::filesystem::path& dir, const analysis::SpectrumReport& report,
                          const analysis::UniformSeries& series, const analysis::SpectrumSettings& settings,
                          const analysis::SeriesSource& source, int bins_per_decade);

}  // namespace rheochaos::recording
