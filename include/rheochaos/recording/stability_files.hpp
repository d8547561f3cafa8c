#pragma once
// The CSV files of the model's linear-stability commands (formats: notes/io-formats.md, "Model
// commands"), each with the provenance and model metadata lines, written into `dir` (created if
// needed; std::runtime_error naming it otherwise):
//   stability      dispersion.csv     k, re/im Ω of both branches        (with a dispersion table)
//   flowcurve      flowcurve.csv      sigma, gdot, gdot0, dgdot_dsigma, regime
//   phase-diagram  phase_diagram.csv  the windows at every φ (L = ∞, then per finite L)
//                  paths.csv          the flow curves along the reference paths
#include <filesystem>

#include "rheochaos/model/model_parameters.hpp"
#include "rheochaos/stability/flow_curve_table.hpp"
#include "rheochaos/stability/phase_diagram_map.hpp"
#include "rheochaos/stability/point_analysis.hpp"

namespace rheochaos::recording {

void write_dispersion(const std::filesystem::path& dir, const stability::PointAnalysis& analysis,
                      const model::ModelParameters& params);
void write_flow_curve_table(const std::filesystem::path& dir, const stability::FlowCurveTable& table,
                            const model::ModelParameters& params);
void write_phase_diagram(const std::filesystem::path& dir, const stability::PhaseDiagram& diagram,
                         const model::ModelParameters& params);

}  // namespace rheochaos::recording
