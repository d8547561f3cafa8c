#include "rheochaos/reports/sweep_report.hpp"

#include <cstdio>

#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const sweep::Summary& s) {
  nlohmann::json classes = nlohmann::json::object();
  for (const auto& [name, count] : s.classes) classes[name] = count;
  return {{"file", s.file.string()}, {"fingerprint", s.fingerprint}, {"tasks", s.tasks},
          {"resumed", s.resumed},    {"computed", s.computed},       {"torn_line", s.torn_line},
          {"complete", s.complete},  {"stopped", s.stopped},         {"workers", s.workers},
          {"ranks", s.ranks},        {"seconds", number_or_null(s.seconds)}, {"classes", classes}};
}

std::string to_text(const sweep::Summary& s) {
  std::size_t rows = 0;
  for (const auto& [name, count] : s.classes) rows += count;
  char head[512];
  std::snprintf(head, sizeof head, "%s: %zu of %zu rows (%zu read back, %zu computed on %d worker%s%s in %.1f s)%s",
                s.file.string().c_str(), rows, s.tasks, s.resumed, s.computed, s.workers, s.workers == 1 ? "" : "s",
                s.ranks > 1 ? (", " + std::to_string(s.ranks) + " MPI ranks").c_str() : "", s.seconds,
                s.complete ? "" : (s.stopped ? "; stopped: --resume continues" : "; incomplete"));
  std::string text = head;
  std::string separator = "; ";
  for (const auto& [name, count] : s.classes) {
    text += separator + name + " " + std::to_string(count);
    separator = ", ";
  }
  return text + "\n";
}

}  // namespace rheochaos::reports
