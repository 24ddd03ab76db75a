#include "cueing/integrator.hpp"

#include <cmath>
#include <stdexcept>

namespace aw::cueing {

FilterCoefficients integrator(IntegratorKind kind, double sample_period_s) {
  if (!(std::isfinite(sample_period_s) && sample_period_s > 0.0)) {
    throw std::invalid_argument("integrator sample period must be positive");
  }
  const double t = sample_period_s;
  if (kind == IntegratorKind::rectangular) return normalised({{t}, {1.0, -1.0}});
  return normalised({{0.5 * t, 0.5 * t}, {1.0, -1.0}});
}

}  // namespace aw::cueing
