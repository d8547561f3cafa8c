#include "rheochaos/recording/flow_curve_fit_directory.hpp"

#include <fstream>
#include <stdexcept>

#include "rheochaos/fit/fit_report.hpp"
#include "rheochaos/io/output_directory.hpp"
#include "rheochaos/recording/fit_files.hpp"

namespace rheochaos::recording {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!text.empty() && text.back() != '\n') out << '\n';
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace

std::vector<std::filesystem::path> write_flow_curve_fit_directory(const std::filesystem::path& dir,
                                                                  const std::string& fit_json,
                                                                  const std::vector<fit::FlowCurveData>& data,
                                                                  const fit::FlowCurveStudy& study) {
  const auto root = io::create_output_directory(dir);
  std::vector<std::filesystem::path> written{root / "fit.json", root / "residuals.csv"};
  write_text(written[0], fit_json);
  write_residuals(written[1], data, study.flow);
  // A model file needs the units (b > 0) and one a(φ): the law's, or the single set's constant.
  if (study.units && (study.law || data.size() == 1)) {
    written.push_back(root / "model.toml");
    write_text(written.back(), fit::model_file_text(study.flow, study.law_or_null(), *study.units,
                                                    {"rheochaos fit flowcurve: read with --config FILE"}));
  }
  return written;
}

}  // namespace rheochaos::recording
