"""The judge's own model of follow_the_leader placement, to tell a follower that slides fast
from one that leaps (body_judge's follower_jump check). Shares no code with the simulator:
it rebuilds the head's path from the trace alone and places each follower at the first point
behind its predecessor, walking back along that path, at a straight distance of one hitch
(docs/robot.md, "Rigid hitch").

A follower rounding a corner at right angles moves like the square root of its predecessor's
move (and the composition of such corners like a 4th or 5th root), so no bound on one step's
move tells a fast slide from a leap. Here the step is bisected on the rebuilt path down to
ARC_RESOLUTION: a leap (a discontinuity) keeps its size however small the interval, a slide
of the k-th root shrinks by SCALE ** (1 / k) >= SCALE ** (1 / 5) when the interval does by
SCALE, so a follower is said to leap only if its move over the finest interval is at least
KEEP of its move over an interval SCALE times wider round the same place.
"""
import math

ARC_RESOLUTION = 1e-12   # [m] of the head's arc; above the rounding of arcs of ~1 km
SCALE = 1e6              # a 5th-root slide shrinks by 15.8 over it, a leap by nothing
KEEP = 0.5
MIN_LEAP_M = 1e-6        # a follower moving less over the finest interval stood still
MATCH_M = 1e-6           # the rebuilt placement must meet the trace's poses this closely


class HeadPath:
    """A polyline with arc lengths: the head's path, truncated and extended as it drives."""

    def __init__(self, points):
        self.points = [tuple(p) for p in points]
        self.arcs = [0.0]
        for a, b in zip(self.points, self.points[1:]):
            self.arcs.append(self.arcs[-1] + math.dist(a, b))

    @property
    def length(self):
        return self.arcs[-1]

    def segment_of(self, s):
        """Index k of the segment points[k] -> points[k + 1] holding arc s (start < s <= end)."""
        lo, hi = 0, len(self.arcs) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if self.arcs[mid] < s:
                lo = mid
            else:
                hi = mid
        return lo

    def point_at(self, s):
        s = min(max(s, 0.0), self.length)
        k = self.segment_of(s)
        a, b = self.points[k], self.points[k + 1]
        span = self.arcs[k + 1] - self.arcs[k]
        t = 0.0 if span <= 0.0 else (s - self.arcs[k]) / span
        return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))

    def truncate(self, s):
        k = self.segment_of(s)
        end = self.point_at(s)
        self.points = self.points[:k + 1] + [end]
        self.arcs = self.arcs[:k + 1] + [s]

    def append(self, p):
        self.arcs.append(self.length + math.dist(self.points[-1], p))
        self.points.append(tuple(p))

    def chord_back(self, s, h):
        """Arc of the first point behind arc s at straight distance h (0 if none)."""
        centre = self.point_at(s)
        k = self.segment_of(s)
        end, end_arc = centre, s
        while True:
            start = self.points[k]
            ax, ay = start[0] - end[0], start[1] - end[1]
            length2 = ax * ax + ay * ay
            if math.dist(start, centre) >= h and length2 > 0.0:
                ox, oy = end[0] - centre[0], end[1] - centre[1]
                b = ox * ax + oy * ay
                c = ox * ox + oy * oy - h * h
                root = math.sqrt(max(0.0, b * b - length2 * c))
                t = -c / (b + root) if b > 0.0 else (root - b) / length2
                t = min(max(t, 0.0), 1.0)
                return end_arc - t * (end_arc - self.arcs[k])
            if k == 0:
                return 0.0
            end, end_arc = start, self.arcs[k]
            k -= 1

    def placement(self, s, h, rakes):
        """Every rake's centre with the head at arc s, head first."""
        arcs = [s]
        for _ in range(rakes - 1):
            arcs.append(self.chord_back(arcs[-1], h))
        return [self.point_at(a) for a in arcs]


def _largest_move(path, a, b, h, rakes):
    pa, pb = path.placement(a, h, rakes), path.placement(b, h, rakes)
    return max(math.dist(p, q) for p, q in zip(pa[1:], pb[1:]))


def leaps(path, a, b, h, rakes):
    """Whether some follower leaps while the head moves from arc a to arc b of `path`."""
    lo, hi = min(a, b), max(a, b)
    if _largest_move(path, lo, hi, h, rakes) < MIN_LEAP_M:
        return False
    # Follow the half with the larger move down to the resolution: a leap's half keeps it.
    while hi - lo > ARC_RESOLUTION:
        mid = 0.5 * (lo + hi)
        if _largest_move(path, lo, mid, h, rakes) >= _largest_move(path, mid, hi, h, rakes):
            hi = mid
        else:
            lo = mid
    fine = _largest_move(path, lo, hi, h, rakes)
    if fine < MIN_LEAP_M:
        return False
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo) * SCALE
    wide = _largest_move(path, max(min(a, b), centre - half), min(max(a, b), centre + half),
                         h, rakes)
    return fine >= KEEP * wide


def verify_steps(states, commands, h, rows):
    """For each state index r in `rows` (the step from state r to r + 1), whether some
    follower leaps in it under follow_the_leader, rebuilt from the head's poses and the
    commands: True (a leap), False (a slide), or None where the rebuilt placement does not
    meet the trace (then nothing is proved either way). `states` is (S, N, 3) with the pose
    before step 0 first; commands[k] is step k's, the step from state k to k + 1."""
    rakes = states.shape[1]
    head = states[:, 0, :2]
    tail = states[0, -1, :2]
    # The chain starts straight on its path: the stub from behind the tail to the head.
    dx, dy = head[0][0] - tail[0], head[0][1] - tail[1]
    length = math.hypot(dx, dy)
    back = (tail[0] - dx / length * 2.0 * h, tail[1] - dy / length * 2.0 * h) if length > 0 else tuple(tail)
    path = HeadPath([back, tuple(tail), tuple(head[0])])
    s = path.length
    wanted = set(int(r) for r in rows)
    last = max(wanted, default=-1)
    found = {}
    for k in range(min(len(commands), last + 1)):
        start = s
        if commands[k] == "forward":
            if s < path.length:
                path.truncate(s)
            path.append(tuple(head[k + 1]))
            s = path.length
        elif commands[k] == "reverse":
            s -= math.dist(head[k], head[k + 1])
        if k not in wanted:
            continue
        if commands[k] not in ("forward", "reverse"):
            found[k] = True   # followers moved while the head did not drive
            continue
        ends_met = all(
            max(math.dist(p, tuple(q[:2])) for p, q in zip(path.placement(arc, h, rakes), state))
            < MATCH_M for arc, state in ((start, states[k]), (s, states[k + 1])))
        found[k] = leaps(path, start, s, h, rakes) if ends_met else None
    return found
