#include "evodyn/render/image.hpp"

#include <cstring>

#include "evodyn/base/error.hpp"

namespace evodyn {

RgbImage shrink(const RgbImage& image, int factor) {
  if (factor < 1) throw Error("shrink: factor must be at least 1");
  RgbImage out(image.width / factor, image.height / factor);
  const int area = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          const std::uint8_t* src = image.row(y * factor + dy) + static_cast<std::size_t>(x) * factor * 3 + c;
          for (int dx = 0; dx < factor; ++dx) sum += src[dx * 3];
        }
        out.row(y)[x * 3 + c] = static_cast<std::uint8_t>((sum + area / 2) / area);
      }
    }
  }
  return out;
}

RgbImage side_by_side(const std::vector<RgbImage>& frames, int gap, std::uint8_t gap_grey) {
  if (frames.empty()) return {};
  const int w = frames.front().width;
  const int h = frames.front().height;
  for (const RgbImage& f : frames)
    if (f.width != w || f.height != h) throw Error("side_by_side: frames differ in size");
  const int count = static_cast<int>(frames.size());
  RgbImage out(count * w + (count - 1) * gap, h);
  std::memset(out.pixels.data(), gap_grey, out.pixels.size());
  for (int i = 0; i < count; ++i)
    for (int y = 0; y < h; ++y)
      std::memcpy(out.row(y) + static_cast<std::size_t>(i) * (w + gap) * 3, frames[i].row(y),
                  static_cast<std::size_t>(w) * 3);
  return out;
}

}  // namespace evodyn
