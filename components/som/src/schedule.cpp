#include "conbe/som/schedule.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace conbe::som {

double Schedule::lambda_epochs() const {
  return epochs / std::log(sigma0);  // eq. 2-14
}

double Schedule::sigma(double t_epochs) const {
  return sigma0 * std::exp(-t_epochs / lambda_epochs());  // eq. 2-13
}

double Schedule::eta(double t_epochs) const {
  return eta0 * std::exp(-t_epochs / tau_epochs);  // eq. 2-19
}

void Schedule::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("SOM schedule: " + what); };
  if (!(epochs >= 1.0) || !std::isfinite(epochs)) bad("T (epochs) must be >= 1, got " + std::to_string(epochs));
  if (!(eta0 > 0.0 && eta0 <= 1.0)) bad("eta0 must be in (0, 1], got " + std::to_string(eta0));
  if (!(sigma0 > 1.0) || !std::isfinite(sigma0))
    bad("sigma0 must be > 1 (lambda = T / ln(sigma0), eq. 2-14), got " + std::to_string(sigma0));
  if (!(tau_epochs > 0.0) || !std::isfinite(tau_epochs)) bad("tau must be > 0, got " + std::to_string(tau_epochs));
}

}  // namespace conbe::som
