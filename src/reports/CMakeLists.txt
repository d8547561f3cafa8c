# JSON (and terminal) forms of the library's results, shared by the CLI (--json) and the Python
# module, so both faces use one set of field names.
rheochaos_add_module(reports DEPENDS stability analysis fit recording sweep
  SOURCES json_values.cpp stability_reports.cpp stability_text.cpp spectrum_reports.cpp run_reports.cpp
          lyapunov_report.cpp classification_report.cpp fit_reports.cpp dem_reports.cpp run_text.cpp sweep_report.cpp
          series_statistics_report.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json)
