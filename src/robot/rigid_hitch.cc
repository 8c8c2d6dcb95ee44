// Rigid hitch: a follower's centre is the first point behind its predecessor's centre, along
// the head's path, at a straight distance of one hitch spacing.
#include "robot/rigid_hitch.h"

#include <algorithm>
#include <cmath>

namespace centibug::robot_detail {
namespace {

// The larger root t in [0, 1] of length2 t^2 + 2 b t + c = 0 with c <= 0 (the walk starts
// inside the circle), in the form without cancellation: when b > 0 the textbook
// (-b + sqrt(...)) / length2 loses the digits that place a rake near a corner.
double ExitRoot(double b, double c, double length2) {
  const double root = std::sqrt(std::max(0.0, b * b - length2 * c));
  const double t = b > 0.0 ? (b + root > 0.0 ? -c / (b + root) : 0.0) : (root - b) / length2;
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

double ChordBack(const Path& path, double arc, double chord) {
  const std::vector<Vec2>& points = path.points();
  const std::vector<double>& arcs = path.arcs();
  if (points.size() < 2 || arc <= 0.0) return 0.0;
  const Vec2 centre = path.PointAt(arc);
  const double chord2 = chord * chord;
  // Segment k runs from points[k] to points[k + 1]; start with the one holding `arc` and
  // walk back. Along a segment, walking from its end inside the circle, the squared distance
  // to the centre is a convex quadratic, so it leaves the circle at most once: at its larger
  // root.
  auto k = static_cast<std::size_t>(std::upper_bound(arcs.begin(), arcs.end(), arc) -
                                    arcs.begin());
  k = std::min(std::max<std::size_t>(k, 1), points.size() - 1) - 1;
  Vec2 end = centre;
  double end_arc = std::min(arc, arcs[k + 1]);
  for (;; --k) {
    const Vec2 start = points[k];
    const Vec2 along = start - end;  // walking back: from `end` toward `start`
    const double length2 = Dot(along, along);
    if (Dot(start - centre, start - centre) >= chord2 && length2 > 0.0) {
      // |end - centre + t along|^2 = chord^2 for t in (0, 1]: the larger root.
      const Vec2 offset = end - centre;
      const double b = Dot(offset, along);
      const double c = Dot(offset, offset) - chord2;  // <= 0: `end` is inside the circle
      const double t = ExitRoot(b, c, length2);
      return end_arc - t * (end_arc - arcs[k]);
    }
    if (k == 0) return 0.0;
    end = start;
    end_arc = arcs[k];
  }
}

double ChordForward(const Path& path, double arc, double chord) {
  const std::vector<Vec2>& points = path.points();
  const std::vector<double>& arcs = path.arcs();
  if (points.size() < 2 || arc >= path.Length()) return path.Length();
  const Vec2 centre = path.PointAt(arc);
  const double chord2 = chord * chord;
  // Segment k runs from points[k] to points[k + 1]; start with the one holding `arc`.
  auto k = static_cast<std::size_t>(std::upper_bound(arcs.begin(), arcs.end(), arc) -
                                    arcs.begin());
  k = std::min(std::max<std::size_t>(k, 1), points.size() - 1) - 1;
  Vec2 start = centre;
  double start_arc = std::max(arc, arcs[k]);
  for (; k + 1 < points.size(); ++k) {
    const Vec2 end = points[k + 1];
    const Vec2 along = end - start;
    const double length2 = Dot(along, along);
    if (Dot(end - centre, end - centre) >= chord2 && length2 > 0.0) {
      const Vec2 offset = start - centre;
      const double b = Dot(offset, along);
      const double c = Dot(offset, offset) - chord2;
      const double t = ExitRoot(b, c, length2);
      return start_arc + t * (arcs[k + 1] - start_arc);
    }
    start = end;
    start_arc = arcs[k + 1];
  }
  return path.Length();
}

// The first crossing walking back is continuous in the centre except where the path, walked
// back from the centre, touches the circle from inside and turns back in: there a follower
// leaps from that point to the next crossing behind it (or back). Along a segment the squared
// distance to the centre is convex, so it touches from inside only at a vertex W: one at
// exactly `chord` from the centre, every point between the centre and W strictly inside
// (W is the first crossing), and the segment behind W heading back inside. For a centre on
// the drive, |W - (start + d u)| = chord is a quadratic in d; its roots in [0, chord] are
// the only places to look. Only vertices within two chords of the drive's start can be
// reached from a centre at most one chord along it.
bool ChordJumpsDrivingOn(const Path& path, double s, double heading, double chord) {
  const std::vector<Vec2>& points = path.points();
  const std::vector<double>& arcs = path.arcs();
  if (points.size() < 2) return false;
  const Vec2 start = path.PointAt(s);
  const Vec2 u = UnitFromAngle(heading);
  const double chord2 = chord * chord;
  // The path from the drive's start backward: `start`, then the vertices strictly behind s,
  // up to the first one beyond two chords (which can only be the segment behind another).
  std::vector<Vec2> back = {start};
  const auto behind = static_cast<std::size_t>(
      std::lower_bound(arcs.begin(), arcs.end(), s) - arcs.begin());
  for (std::size_t k = behind; k-- > 0;) {
    back.push_back(points[k]);
    if (Dot(points[k] - start, points[k] - start) > 4.0 * chord2) break;
  }
  for (std::size_t j = 0; j + 1 < back.size(); ++j) {
    const Vec2 w = back[j];
    const Vec2 r = w - start;
    const double b = Dot(r, u);
    const double discriminant = b * b - (Dot(r, r) - chord2);
    if (discriminant < 0.0) continue;
    const double root = std::sqrt(discriminant);
    for (const double d : {b - root, b + root}) {
      if (d < 0.0 || d > chord) continue;
      const Vec2 centre = start + u * d;
      if (Dot(w - centre, back[j + 1] - w) >= 0.0) continue;  // the path leaves: it slides
      bool first = true;
      for (std::size_t i = 0; i < j && first; ++i) {
        first = Dot(back[i] - centre, back[i] - centre) < chord2;
      }
      if (first) return true;
    }
  }
  return false;
}

}  // namespace centibug::robot_detail
