// Internal to the geometry sources (and their tests): the general convexity test that
// IsConvex falls back on after its shortcut for clear triangles and quadrilaterals.
#pragma once

#include "centibug/geometry.h"

namespace centibug::internal {

/// Every turn that is not collinear (within a relative tolerance) turns the same way, and the
/// turns add up to one full turn. False for fewer than 3 vertices.
bool IsConvexByTurning(const Polygon& polygon);

}  // namespace centibug::internal
