// Which beams of a fan can reach a disc (world- and sensor-internal): the one angle window
// that the static ray casts and the own-body casts both cull their beams with. The window
// only has to hold every beam that can touch the disc (each beam in it is then cast
// exactly), so its angles come from a polynomial with a known error bound rather than
// libm's atan2 and asin, and it is widened by that bound.
#pragma once

#include <algorithm>
#include <cmath>

#include "centibug/geometry.h"

namespace centibug::internal {

/// Calls visit(first, last) for each run of beam indices (within [0, last_beam]) whose angle
/// can meet a disc seen `rel` [rad] from the fan's first beam, `half` [rad] to either side,
/// beams `angle_increment` [rad] apart: one beam to spare on each side for the rounding of
/// the beam angles, tried a turn either way since angles wrap. `rel` may be any number of
/// turns off (a heading that was never wrapped): it is brought within half a turn first.
template <class Visit>
void ForBeamsCovering(double rel, double half, double angle_increment, int last_beam,
                      Visit&& visit) {
  // Exact (std::remainder rounds nothing) and a no-op for |rel| <= pi, the usual case.
  rel = std::remainder(rel, 2.0 * kPi);
  const double period = 2.0 * kPi / angle_increment;  // beams per full turn
  const double lo = (rel - half) / angle_increment;
  const double hi = (rel + half) / angle_increment;
  const double beyond = static_cast<double>(last_beam) + 1.0;
  for (int turn = -2; turn <= 2; ++turn) {
    const double shift = turn * period;
    // A turn whose window ends before beam -1 or starts after beam last + 1 visits nothing
    // (its first would exceed its final below); skipping it saves the ceil and floor.
    if (hi + shift < -1.0 || lo + shift > beyond) continue;
    const double first = std::max(std::ceil(lo + shift) - 1.0, 0.0);
    const double final_beam =
        std::min(std::floor(hi + shift) + 1.0, static_cast<double>(last_beam));
    if (first <= final_beam) visit(static_cast<int>(first), static_cast<int>(final_beam));
  }
}

/// atan2(y, x) in [-pi, pi] to within kCoarseAtanError [rad]: octant reduction, then an odd
/// polynomial in a = min/max fitted to atan on [0, 1] (our least-squares minimax fit; its
/// largest error, 1.15e-5 rad, measured on 2e7 points there). Not finite for (0, 0).
inline constexpr double kCoarseAtanError = 1.2e-5;
inline double CoarseAtan2(double y, double x) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double a = std::min(ax, ay) / std::max(ax, ay);
  const double s = a * a;
  double r =
      ((((0.02084712 * s - 0.08516031) * s + 0.18016184) * s - 0.33030538) * s + 0.99986636) *
      a;
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}

/// Each angle of the window is widened by this [rad]: many times CoarseAtan2's error bound,
/// so that the rounding of the few operations around it cannot matter either.
inline constexpr double kCoarseWindowSlack = 1e-4;
static_assert(kCoarseWindowSlack > 4.0 * kCoarseAtanError);

/// ForBeamsCovering for a disc of `radius` whose centre lies at `v` = centre - origin, at
/// distance dist = |v| > radius, from a fan whose first beam points at heading + angle_min:
/// a window that holds the one of the exact angles (atan2 of v, asin(radius / dist)), as
/// each coarse angle is within kCoarseWindowSlack of its exact value.
template <class Visit>
void ForBeamsReachingDisc(Vec2 v, double dist, double radius, double heading, double angle_min,
                          double angle_increment, int last_beam, Visit&& visit) {
  // asin(radius / dist) is the angle of the tangent: atan2(radius, sqrt(dist^2 - radius^2)).
  const double tangent = std::sqrt(std::max(dist * dist - radius * radius, 0.0));
  const double half = CoarseAtan2(radius, tangent) + 2.0 * kCoarseWindowSlack;
  const double rel = CoarseAtan2(v.y, v.x) - heading - angle_min;
  ForBeamsCovering(rel, half, angle_increment, last_beam, visit);
}

}  // namespace centibug::internal
