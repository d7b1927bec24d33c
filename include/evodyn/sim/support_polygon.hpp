#pragma once
// Static stability: a point (the centre of mass) is supported while it lies, in the ground
// plane, inside the polygon of the feet that are down.
#include <span>

namespace evodyn {

// Whether `point` (x, y) lies inside the convex hull of `feet` (each x, y, ...); a point on an
// edge counts as supported. Fewer than three feet support nothing.
bool over_support_polygon(const double* point, std::span<const double* const> feet);

}  // namespace evodyn
