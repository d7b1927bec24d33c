#include "evodyn/sim/support_polygon.hpp"

namespace evodyn {
namespace {

double cross(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool in_triangle(const double* p, const double* a, const double* b, const double* c) {
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool has_neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool has_pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

}  // namespace

bool over_support_polygon(const double* point, std::span<const double* const> feet) {
  // The point is inside the convex hull exactly when it is inside some triangle of the feet
  // (Caratheodory); six feet make at most 20 triangles.
  const std::size_t n = feet.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        if (in_triangle(point, feet[a], feet[b], feet[c])) return true;
  return false;
}

}  // namespace evodyn
