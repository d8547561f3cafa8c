#include "rheochaos/reports/dem_reports.hpp"

#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const recording::DemSummary::Fields& fields) {
  auto j = nlohmann::json::object();
  for (const auto& [name, value] : fields) {
    const auto* number = std::get_if<double>(&value);
    j[name] = number ? number_or_null(*number) : std::visit([](const auto& v) { return nlohmann::json(v); }, value);
  }
  return j;
}

nlohmann::json to_json(const recording::DemSummary& summary) {
  auto j = to_json(summary.fields);
  if (!summary.flow_curve) return j;
  j["points"] = nlohmann::json::array();
  for (const auto& point : summary.points) j["points"].push_back(to_json(point));
  return j;
}

nlohmann::json to_json(const recording::LammpsExportFiles& f) {
  nlohmann::json j{{"data", f.data.string()}, {"input", f.input.string()}, {"steps", f.steps}, {"particles", f.particles}};
  if (f.configuration) j["configuration"] = f.configuration->string();
  if (f.gap) j["gap"] = *f.gap;
  return j;
}

nlohmann::json to_json(const recording::LammpsThermo& thermo) {
  auto j = to_json(thermo.summary.fields);
  j["columns"] = thermo.table.columns;
  return j;
}

}  // namespace rheochaos::reports
