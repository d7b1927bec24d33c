#pragma once
// Where a coloured thing sits in a rendered frame: the centre of the pixels a
// colour test accepts (render tests compare it with the camera's projection).
#include <cstdint>

#include "evodyn/render/image.hpp"

namespace evodyn::testing_support {

struct Centroid {
  double x = 0, y = 0;
  int count = 0;
};

template <class IsColour>
Centroid pixel_centroid(const RgbImage& image, IsColour is_colour) {
  Centroid c;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.row(y) + x * 3;
      if (is_colour(p[0], p[1], p[2])) {
        c.x += x + 0.5;
        c.y += y + 0.5;
        ++c.count;
      }
    }
  if (c.count > 0) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

}  // namespace evodyn::testing_support
