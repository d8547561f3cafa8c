#include "rheochaos/model/model_parameters.hpp"

#include <sstream>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::model {

FlowCurve ModelParameters::flow_curve(double phi) const {
  return FlowCurve{packing_law->a(phi), b, c, negative_stress};
}

void ModelParameters::validate() const {
  if (!packing_law) throw std::invalid_argument("no a(phi) law given");
  FlowCurve{0.0, b, c, negative_stress}.validate();
  base::require_positive("Gamma", Gamma);
  base::require_non_negative("brake width", brake_width);  // the other rates ignore it
}

void validate_brake_width(RelaxationRate rate, double width) {
  base::require_non_negative("brake width", width);
  if (width > 0 && rate != RelaxationRate::braked) {
    throw std::invalid_argument("brake width " + base::format_value(width) + " needs relaxation braked, not " +
                                to_string(rate));
  }
}

std::string ModelParameters::description() const {
  std::ostringstream out;
  out.precision(17);
  out << "b=" << b << ", c=" << c << ", Gamma=" << Gamma << ", a(phi): " << packing_law->description()
      << ", negative stress: " << to_string(negative_stress)
      << ", relaxation rate: " << to_string(relaxation_rate);
  if (effective_brake_width() > 0) out << ", brake width: " << brake_width;
  return out.str();
}

const char* to_string(NegativeStress n) {
  switch (n) {
    case NegativeStress::odd_extension: return "odd-extension";
    case NegativeStress::reject: return "reject";
  }
  return "?";
}

const char* to_string(RelaxationRate r) {
  switch (r) {
    case RelaxationRate::literal: return "literal";
    case RelaxationRate::absolute: return "absolute";
    case RelaxationRate::positive: return "positive";
    case RelaxationRate::braked: return "braked";
  }
  return "?";
}

}  // namespace rheochaos::model
