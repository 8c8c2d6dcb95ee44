// Which beams of a fan can reach a disc (world- and sensor-internal): the one angle window
// that the static ray casts and the own-body casts both cull their beams with.
#pragma once

#include <algorithm>
#include <cmath>

#include "centibug/geometry.h"

namespace centibug::internal {

/// Calls visit(first, last) for each run of beam indices (within [0, last_beam]) whose angle
/// can meet a disc seen `rel` [rad] from the fan's first beam, `half` [rad] to either side,
/// beams `angle_increment` [rad] apart: one beam to spare on each side for the rounding of
/// the beam angles, tried a turn either way since angles wrap.
template <class Visit>
void ForBeamsCovering(double rel, double half, double angle_increment, int last_beam,
                      Visit&& visit) {
  const double period = 2.0 * kPi / angle_increment;  // beams per full turn
  const double lo = (rel - half) / angle_increment;
  const double hi = (rel + half) / angle_increment;
  for (int turn = -2; turn <= 2; ++turn) {
    const double shift = turn * period;
    const double first = std::max(std::ceil(lo + shift) - 1.0, 0.0);
    const double final_beam =
        std::min(std::floor(hi + shift) + 1.0, static_cast<double>(last_beam));
    if (first <= final_beam) visit(static_cast<int>(first), static_cast<int>(final_beam));
  }
}

}  // namespace centibug::internal
