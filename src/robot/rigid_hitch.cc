// Rigid hitch: a follower's centre is the first point behind its predecessor's centre, along
// the head's path, at a straight distance of one hitch spacing.
#include "robot/rigid_hitch.h"

#include <algorithm>
#include <cmath>

namespace centibug::robot_detail {
namespace {

// Relative allowance [1] at the ends of a drive's interval of roots (ChordJumpsDrivingOn).
constexpr double kEndSpare = 1e-9;

// The larger root t in [0, 1] of length2 t^2 + 2 b t + c = 0 with c <= 0 (the walk starts
// inside the circle), in the form without cancellation: when b > 0 the textbook
// (-b + sqrt(...)) / length2 loses the digits that place a rake near a corner.
double ExitRoot(double b, double c, double length2) {
  const double root = std::sqrt(std::max(0.0, b * b - length2 * c));
  const double t = b > 0.0 ? (b + root > 0.0 ? -c / (b + root) : 0.0) : (root - b) / length2;
  return std::clamp(t, 0.0, 1.0);
}

// The path from the point at arc s backward: that point, then the vertices strictly behind s,
// up to the first one beyond two chords of it (which can only be the segment behind another):
// every vertex a follower of a head at most one chord on from there can reach. A vertex at
// the place of the one before is left out: a segment of no length has no direction, and a
// reverse may stop a rounding error past a vertex, which put the vertex itself next.
std::vector<Vec2> WalkBack(const Path& path, double s, double chord) {
  const std::vector<Vec2>& points = path.points();
  const std::vector<double>& arcs = path.arcs();
  const Vec2 start = path.PointAt(s);
  std::vector<Vec2> back = {start};
  const double same2 = (kEndSpare * chord) * (kEndSpare * chord);
  const auto behind = static_cast<std::size_t>(
      std::lower_bound(arcs.begin(), arcs.end(), s) - arcs.begin());
  for (std::size_t k = behind; k-- > 0;) {
    const Vec2 step = points[k] - back.back();
    if (Dot(step, step) <= same2) continue;
    back.push_back(points[k]);
    if (Dot(points[k] - start, points[k] - start) > 4.0 * chord * chord) break;
  }
  return back;
}

}  // namespace

double ChordBack(const Path& path, double arc, double chord) {
  if (path.points().size() < 2 || arc <= 0.0) return 0.0;
  return ChordBack(path, arc, path.PointAt(arc), chord);
}

double ChordBack(const Path& path, double arc, Vec2 centre, double chord) {
  const std::vector<Vec2>& points = path.points();
  const std::vector<double>& arcs = path.arcs();
  if (points.size() < 2 || arc <= 0.0) return 0.0;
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
  if (path.points().size() < 2) return false;
  const Vec2 start = path.PointAt(s);
  const Vec2 u = UnitFromAngle(heading);
  const double chord2 = chord * chord;
  const std::vector<Vec2> back = WalkBack(path, s, chord);
  for (std::size_t j = 0; j + 1 < back.size(); ++j) {
    const Vec2 w = back[j];
    const Vec2 r = w - start;
    const double b = Dot(r, u);
    const double discriminant = b * b - (Dot(r, r) - chord2);
    if (discriminant < 0.0) continue;
    const double root = std::sqrt(discriminant);
    // The ends of [0, chord] with a little to spare: the drive's start itself has its root at
    // exactly d = chord, which rounding may put a hair beyond it.
    const double spare = kEndSpare * chord;
    for (const double d : {b - root, b + root}) {
      if (d < -spare || d > chord + spare) continue;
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

// The centres H at which vertex W = back[j] leaps (ChordJumpsDrivingOn's three conditions)
// lie on the circle of radius `chord` round W: H = W + chord e(phi). The segment behind W
// heads back inside for phi within 90 degrees of the direction to back[j + 1]; every vertex X
// between is strictly inside for phi within acos(|X - W| / 2 chord) of the direction to X
// (and d <= chord is the drive's start among them; for W the start itself, d = chord). Each
// is an arc shorter than half the circle, so together they are one arc or none. Its headings
// seen from the start, a continuous image of the arc, are one interval, whose ends are the
// arc's ends or the tangents from the start.
double LeapFreeTurn(const Path& path, double s, double heading, double chord, int sign,
                    double max_turn) {
  if (path.points().size() < 2 || !(max_turn > 0.0)) return std::max(0.0, max_turn);
  const double direction = sign >= 0 ? 1.0 : -1.0;
  const std::vector<Vec2> back = WalkBack(path, s, chord);
  const Vec2 start = back.front();
  double room = max_turn;
  for (std::size_t j = 0; j + 1 < back.size() && room > 0.0; ++j) {
    const Vec2 w = back[j];
    const double centre = AngleOf(back[j + 1] - w);
    double lo = -0.5 * kPi;
    double hi = 0.5 * kPi;
    for (std::size_t i = 0; i < j && lo < hi; ++i) {
      const double r = Norm(back[i] - w);
      if (r >= 2.0 * chord) {
        lo = hi;
        break;
      }
      const double off = WrapAngle(AngleOf(back[i] - w) - centre);
      const double half = std::acos(r / (2.0 * chord));
      lo = std::max(lo, off - half);
      hi = std::min(hi, off + half);
    }
    // Every condition is strict: the arc is open, and its very ends (driving straight on
    // along a segment's own line, say) do not leap.
    lo += kEndSpare;
    hi -= kEndSpare;
    if (!(lo < hi)) continue;
    // Turn offsets (in `direction`, from `heading`) of the centres' headings, unwrapped along
    // the arc from its first end.
    std::vector<double> phis = {lo, hi};
    const Vec2 to_w = w - start;
    const double dist = Norm(to_w);
    if (j > 0 && dist >= chord) {
      for (const double side : {-1.0, 1.0}) {
        const double tangent =
            WrapAngle(AngleOf(to_w) + side * std::acos(-chord / dist) - centre);
        if (tangent > lo && tangent < hi) phis.push_back(tangent);
      }
    }
    std::sort(phis.begin(), phis.end());
    const auto offset = [&](double phi) {
      const Vec2 h = w + UnitFromAngle(centre + phi) * chord;
      return direction * WrapAngle(AngleOf(h - start) - heading);
    };
    double first = offset(phis.front());
    double low = first;
    double high = first;
    double previous = first;
    for (std::size_t k = 1; k < phis.size(); ++k) {
      const double o = previous + WrapAngle(offset(phis[k]) - previous);
      low = std::min(low, o);
      high = std::max(high, o);
      previous = o;
    }
    // The interval may be a turn off: the one that meets [0, room] counts.
    for (const double shift : {-2.0 * kPi, 0.0, 2.0 * kPi}) {
      if (high + shift > 0.0 && low + shift < room) {
        room = std::max(0.0, low + shift - kEndSpare);
      }
    }
  }
  return room;
}

}  // namespace centibug::robot_detail
