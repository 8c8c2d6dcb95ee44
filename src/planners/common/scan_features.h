// Scan features shared by the bug planners: clusters of consecutive returns and the open
// points at their ends (MCSB section 2.1.2 and eq 1; PointBug's "sudden points").
#pragma once

#include <cstddef>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/range_sensor.h"

namespace centibug::planners {

/// A run of consecutive beams with returns and no range jump between neighbours.
struct ScanCluster {
  std::size_t first = 0;
  std::size_t last = 0;
};

/// An end of a cluster next to a beam that returns nothing or a farther range.
struct OpenPoint {
  std::size_t beam = 0;
  Vec2 point;          ///< world frame (eq 1)
  double range = 0.0;  ///< [m] from the sensor
  /// +1: the free side is toward higher beam indices (counter-clockwise, the sensor's left);
  /// -1: toward lower indices (clockwise, the sensor's right).
  int free_side = 0;
  std::size_t cluster = 0;  ///< index into ScanFeatures::clusters
};

struct ScanFeatures {
  std::vector<ScanCluster> clusters;
  std::vector<OpenPoint> open_points;
};

struct FeatureParams {
  /// Smallest range jump [m] between neighbouring beams that separates two obstacles.
  double delta_d_min = 0.05;
  /// Steepest incidence on a wall still seen as one surface [rad]: a wall at range d seen at
  /// incidence phi jumps about d * dtheta * tan(phi) between beams (mcsb-reading.md M4).
  double max_incidence = DegToRad(80.0);

  bool operator==(const FeatureParams&) const = default;
};

/// Whether the scan saw through the place p: the beams at p's bearing and on both sides of it
/// all reached farther than p by `margin` [m]. A static obstacle at p cannot pass that test.
bool ScanSeesThrough(const Scan& scan, Vec2 p, double margin);

/// (*points)[i] = *scan.HitPoint(i), bit for bit, for every beam i with a return (the value
/// at a beam without one is unspecified; the size is scan.size()). Faster than HitPoint beam
/// by beam: the beams' sines and cosines are kept per thread for the last sensor heading seen,
/// and a chain driving straight keeps its heading from scan to scan.
void HitPoints(const Scan& scan, std::vector<Vec2>* points);

/// The jump threshold delta_d at range d for a scan with the given angular step.
double DeltaD(double range, double angle_increment, const FeatureParams& params);

/// Clusters and open points. A cluster end at the edge of the field of view is not an open
/// point (what lies beyond is unknown), nor is an end next to a nearer return (occluded).
ScanFeatures ExtractFeatures(const Scan& scan, const FeatureParams& params);

}  // namespace centibug::planners
