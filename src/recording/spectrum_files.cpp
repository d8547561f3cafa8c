#include "rheochaos/recording/spectrum_files.hpp"

#include "rheochaos/analysis/log_binning.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/io/output_directory.hpp"

namespace rheochaos::recording {

void write_spectrum_files(const std::filesystem::path& dir, const analysis::SpectrumReport& report,
                          const analysis::UniformSeries& series, const analysis::SpectrumSettings& settings,
                          const analysis::SeriesSource& source, int bins_per_decade) {
  using base::format_value;
  io::create_output_directory(dir);
  const auto& s = report.spectrum;
  const auto& peaks = report.peaks;
  auto meta = io::provenance();
  for (const auto& [key, value] :
       io::Metadata{{"command", "spectrum"}, {"input", source.file}, {"column", source.column},
                    {"method", std::string(analysis::to_string(settings.method))},
                    {"sample_interval", format_value(series.dt)}, {"resolution", format_value(s.resolution)},
                    {"mean", format_value(report.mean)}, {"std", format_value(report.standard_deviation)},
                    {"stationary", report.stationary ? "true" : "false"},
                    {"omega_peak", peaks.omega_peak ? format_value(*peaks.omega_peak) : "none"},
                    {"fundamental", peaks.fundamental ? format_value(*peaks.fundamental) : "none"},
                    {"convention", "c = two-sided FT of the autocorrelation; sum(density*domega) = variance"}}) {
    meta.emplace_back(key, value);
  }
  io::CsvWriter full(dir / "spectrum.csv", {"omega", "c", "density"}, meta);
  for (std::size_t j = 0; j < s.omega.size(); ++j) full.write_row({s.omega[j], s.c[j], s.density[j]});
  const auto binned = analysis::log_binned(s, bins_per_decade);
  io::CsvWriter log(dir / "spectrum_log.csv", {"omega", "c", "density", "count"}, meta);
  for (std::size_t j = 0; j < binned.omega.size(); ++j) {
    log.write_row({binned.omega[j], binned.c[j], binned.density[j], static_cast<double>(binned.counts[j])});
  }
}

}  // namespace rheochaos::recording
