#pragma once
// The terminal form of the linear-stability results: what `rheochaos stability | flowcurve |
// phase-diagram` print without --json (a few lines, then any table).
#include <string>

#include "rheochaos/stability/flow_curve_table.hpp"
#include "rheochaos/stability/phase_diagram_map.hpp"
#include "rheochaos/stability/point_analysis.hpp"

namespace rheochaos::reports {

[[nodiscard]] std::string to_text(const stability::PointAnalysis& analysis);
[[nodiscard]] std::string to_text(const stability::FlowCurveTable& table);
[[nodiscard]] std::string to_text(const stability::PhaseDiagram& diagram);

}  // namespace rheochaos::reports
