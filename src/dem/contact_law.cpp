#include "rheochaos/dem/contact_law.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rheochaos/model/validation.hpp"

namespace rheochaos::dem {

void ContactParameters::validate() const {
  model::require_positive("k_n", k_n);
  model::require_non_negative("eta_n", eta_n);
  model::require_non_negative("k_t", k_t);
  model::require_non_negative("eta_t", eta_t);
  if (!std::isfinite(mu) || mu < 0.0) {
    throw std::invalid_argument("friction coefficient mu = " + model::format_value(mu) +
                                " must be finite and >= 0");
  }
}

CollisionPrediction closed_form_collision(double k, double eta, double m_eff, bool clip_attractive) {
  model::require_positive("k", k);
  model::require_non_negative("eta", eta);
  model::require_positive("m_eff", m_eff);
  const double w0sq = k / m_eff;
  const double g = 0.5 * eta;
  const double wsq = w0sq - g * g;
  if (wsq <= 0.0) {
    throw std::invalid_argument("overdamped contact (eta/2 = " + model::format_value(g) +
                                " >= sqrt(k/m_eff) = " + model::format_value(std::sqrt(w0sq)) +
                                "): no closed-form rebound");
  }
  const double w = std::sqrt(wsq);
  if (!clip_attractive) {
    const double tc = std::numbers::pi / w;
    return {std::exp(-g * tc), tc};
  }
  const double theta = std::numbers::pi - std::atan2(2.0 * g * w, w0sq - 2.0 * g * g);
  const double tf = theta / w;
  return {std::exp(-g * tf) * (g * std::sin(theta) - w * std::cos(theta)) / w, tf};
}

}  // namespace rheochaos::dem
