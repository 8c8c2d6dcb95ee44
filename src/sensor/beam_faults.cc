// Dropout and spurious returns (see beam_faults.h, docs/noise.md).
#include "sensor/beam_faults.h"

#include <algorithm>
#include <limits>

namespace centibug::sensor_internal {

double ApplyBeamFault(double measured, double truth, const RangeSensorDef& def, Rng& rng,
                      bool* faulted) {
  if (faulted != nullptr) *faulted = true;
  const double u = rng.Uniform();
  if (u < def.dropout) return std::numeric_limits<double>::infinity();
  if (u < def.dropout + def.spurious) {
    // A false echo nearer than whatever the beam really hits (dust, a reflection): never
    // longer than the true range, so it can invent an obstacle but never hide one behind it.
    const double far = std::min(truth, def.range_max);
    if (far > def.range_min) return rng.Uniform(def.range_min, far);
  }
  if (faulted != nullptr) *faulted = false;
  return measured;
}

}  // namespace centibug::sensor_internal
