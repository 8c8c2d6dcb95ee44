// Dropout and spurious returns of one beam (docs/noise.md), after the noise protocol of
// McGuire, de Croon and Tuyls, "A comparative study of bug algorithms for robot navigation",
// Robotics and Autonomous Systems 121, 2019: false negatives and false positives of a range
// sensor, next to Gaussian range noise.
#pragma once

#include "centibug/random.h"
#include "centibug/range_sensor.h"

namespace centibug::sensor_internal {

/// The range beam reports after its faults. `measured` is the range after Gaussian noise and
/// the range limits (+inf = no return); `truth` the noise-free cast (+inf = nothing within
/// range_max). One Uniform() decides the beam: below dropout it returns nothing, below
/// dropout + spurious it returns a second Uniform() in [range_min, min(truth, range_max))
/// (unchanged if that interval is empty), otherwise `measured`. `*faulted` (if given) says
/// whether the beam was dropped or replaced, i.e. no longer reports what it hit.
double ApplyBeamFault(double measured, double truth, const RangeSensorDef& def, Rng& rng,
                      bool* faulted = nullptr);

}  // namespace centibug::sensor_internal
