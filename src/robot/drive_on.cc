// Joint angles along a straight drive after a turn, for rigid hitches.
//
// With rigid hitches every follower's place is a function of its predecessor's place on the
// path (robot_detail::ChordBack), so the joint of follower i >= 2 is a function J(p) of the
// arc p of rake i - 2 alone (the angle between the chords P(p) -> Q and Q -> R, Q one hitch
// behind P and R one behind Q), and the head's joint is a function J0(d) of the distance d
// driven (the head's heading against the chord from rake 1). Driving straight on moves p
// forward; configurations with p on the travelled path were met before, when the head was
// there, and checked then. New ones have p on the straight drive: p in [0, 2h] (beyond that,
// P, Q and R all lie on the drive and J = 0), and d in [0, h] for the head's joint.
//
// The placements solve circle-path intersections, so J has no closed-form extremes. Both
// functions are smooth between breakpoints, where a rake behind the front one passes a path
// vertex; each piece between breakpoints is sampled and its best sample refined by golden-
// section search (to about 1e-9 of the piece). (The follow-the-leader model's joints were
// affine pieces with closed-form extremes; see docs/robot.md.)
#include "robot/drive_on.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "robot/rigid_hitch.h"

namespace centibug::robot_detail {
namespace {

constexpr int kSamplesPerPiece = 4;
constexpr int kGoldenIterations = 28;

// Max of f over the pieces between consecutive `cuts` (sorted, covering the domain): each
// piece is sampled, then searched by golden section around its best sample (always: next to
// a right-angle corner a joint rises like a square root, so no bound on its curvature tells
// which pieces could be skipped). Stops early once a value above stop_above is seen.
template <typename Joint>
double PiecewiseMax(const Joint& f, const std::vector<double>& cuts, double stop_above) {
  constexpr double kInverseGolden = 0.6180339887498949;
  double worst = 0.0;
  for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
    const double a = cuts[piece];
    const double step = (cuts[piece + 1] - a) / kSamplesPerPiece;
    if (!(step > 0.0)) continue;
    int best = 0;
    double best_value = -1.0;
    for (int k = 0; k <= kSamplesPerPiece; ++k) {
      const double v = f(a + step * k);
      if (v > best_value) best_value = v, best = k;
    }
    worst = std::max(worst, best_value);
    if (worst > stop_above) return worst;
    double lo = a + step * std::max(0, best - 1);
    double hi = a + step * std::min(kSamplesPerPiece, best + 1);
    double x1 = hi - kInverseGolden * (hi - lo);
    double x2 = lo + kInverseGolden * (hi - lo);
    double f1 = f(x1);
    double f2 = f(x2);
    for (int i = 0; i < kGoldenIterations; ++i) {
      if (f1 < f2) {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + kInverseGolden * (hi - lo);
        f2 = f(x2);
      } else {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - kInverseGolden * (hi - lo);
        f1 = f(x1);
      }
    }
    worst = std::max({worst, f1, f2});
    if (worst > stop_above) return worst;
  }
  return worst;
}

// Sorted cuts of [0, length]: its ends and the values in between.
std::vector<double> Cuts(std::vector<double> inside, double length) {
  std::vector<double> cuts = {0.0, length};
  for (const double x : inside) {
    if (x > 0.0 && x < length) cuts.push_back(x);
  }
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

}  // namespace

double MaxJointDrivingOn(const Path& path, double s, double back_arc, double heading,
                         double spacing, int rakes, double stop_above) {
  assert(rakes >= 2 && spacing > 0.0);
  const double h = spacing;
  // The stretch of path the new configurations can reach: from one hitch behind where rake
  // min(2, rakes - 1) is now (followers only move forward while the head drives on) to the
  // head, then the straight drive.
  const double from = ChordBack(path, back_arc, h);
  Path local;
  local.Append(path.PointAt(from));
  const std::vector<double>& arcs = path.arcs();
  const std::vector<Vec2>& points = path.points();
  for (auto k = static_cast<std::size_t>(std::upper_bound(arcs.begin(), arcs.end(), from) -
                                         arcs.begin());
       k < points.size() && arcs[k] < s; ++k) {
    local.Append(points[k]);
  }
  const Vec2 head = path.PointAt(s);
  local.Append(head);
  const double head_arc = local.Length();
  local.Append(head + UnitFromAngle(heading) * (3.0 * h));

  // Breakpoints: where the rake one hitch behind (q_cuts) or two hitches behind (r_cuts) the
  // front one passes a vertex of the path, the head's included.
  std::vector<double> q_cuts;
  std::vector<double> r_cuts;
  for (std::size_t k = 0; k + 1 < local.arcs().size(); ++k) {
    const double q_front = ChordForward(local, local.arcs()[k], h);
    q_cuts.push_back(q_front - head_arc);
    r_cuts.push_back(ChordForward(local, q_front, h) - head_arc);
  }
  const auto head_joint = [&](double d) {
    const Vec2 p = local.PointAt(head_arc + d);
    const Vec2 q = local.PointAt(ChordBack(local, head_arc + d, p, h));
    return std::abs(WrapAngle(heading - AngleOf(p - q)));
  };
  double worst = PiecewiseMax(head_joint, Cuts(q_cuts, h), stop_above);
  if (rakes < 3 || worst > stop_above) return worst;
  const auto follower_joint = [&](double p_arc) {
    const double p_at = head_arc + p_arc;
    const Vec2 p = local.PointAt(p_at);
    const double q_at = ChordBack(local, p_at, p, h);
    const Vec2 q = local.PointAt(q_at);
    const Vec2 r = local.PointAt(ChordBack(local, q_at, q, h));
    return std::abs(WrapAngle(AngleOf(p - q) - AngleOf(q - r)));
  };
  q_cuts.insert(q_cuts.end(), r_cuts.begin(), r_cuts.end());
  return std::max(worst, PiecewiseMax(follower_joint, Cuts(q_cuts, 2.0 * h), stop_above));
}

}  // namespace centibug::robot_detail
