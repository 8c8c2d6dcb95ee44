"""Rectangle geometry of the independent body judge (numpy, no centibug code).

A rake is an oriented rectangle: centre (x, y), heading theta (the long axis), half-length
a = (front + rear) / 2 along the heading and half-width b = width / 2 across it
(docs/robot.md, "One rake"). Two convex polygons are disjoint exactly when some edge normal of
one of them separates their projections (the separating axis theorem, Gottschalk, Lin and
Manocha, "OBBTree", SIGGRAPH 1996). For two rectangles the four candidate axes are their own
two axes each, and the smallest projection overlap over those axes is the penetration depth:
the shortest translation that separates them (it lies along one of the edge normals).

Every function works on whole arrays (any shape, broadcast), so a run's frames and rake pairs
are judged in a few numpy calls.
"""
import numpy as np


def wrap_angle(angle):
    """Angles mapped into [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def penetration_depth(xa, ya, tha, xb, yb, thb, half_length, half_width):
    """Penetration depth [m] of rectangle A into rectangle B (both half_length x half_width):
    > 0 when their interiors overlap (the separating distance needed), <= 0 when they are apart
    or touch (minus the gap along the best separating axis of the four; not the Euclidean gap).
    Arguments broadcast against each other; the result has their common shape."""
    return penetration_depth_cs(np.asarray(xb) - np.asarray(xa), np.asarray(yb) - np.asarray(ya),
                                np.cos(tha), np.sin(tha), np.cos(thb), np.sin(thb),
                                half_length, half_width)


def penetration_depth_cs(dx, dy, ca, sa, cb, sb, half_length, half_width):
    """penetration_depth from the centre offset (dx, dy) = c_B - c_A and the cosines and sines
    of both headings (so that callers compute the trigonometry once per rake, not per pair)."""
    # |u_A . u_B| and |u_A . v_B| (= |v_A . u_B|): the cosine and sine of the relative angle.
    cos_rel = np.abs(ca * cb + sa * sb)
    sin_rel = np.abs(ca * sb - sa * cb)
    a, b = half_length, half_width
    # B's half-extent along A's axes equals A's along B's (same rectangle size), so two radii.
    r_along = a + a * cos_rel + b * sin_rel    # on u_A and on u_B
    r_across = b + a * sin_rel + b * cos_rel   # on v_A and on v_B
    depth = r_along - np.abs(ca * dx + sa * dy)
    depth = np.minimum(depth, r_across - np.abs(ca * dy - sa * dx))
    depth = np.minimum(depth, r_along - np.abs(cb * dx + sb * dy))
    depth = np.minimum(depth, r_across - np.abs(cb * dy - sb * dx))
    return depth


def rectangle_corners(x, y, theta, half_length, half_width):
    """The four corners (..., 4, 2) of each rectangle, counter-clockwise from front-right."""
    c, s = np.cos(theta), np.sin(theta)
    corners = []
    for along, across in ((1, -1), (1, 1), (-1, 1), (-1, -1)):
        px = x + along * half_length * c - across * half_width * s
        py = y + along * half_length * s + across * half_width * c
        corners.append(np.stack([px, py], axis=-1))
    return np.stack(corners, axis=-2)
