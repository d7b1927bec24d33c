#pragma once
// An 8-bit RGB image with its top row first (the order of PNG files and video
// frames; OpenGL reads bottom-up, so the renderer flips before filling one).
#include <cstdint>
#include <vector>

namespace evodyn {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3, row-major

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0) {}
  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width * 3; }
  const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width * 3; }
};

// Averages factor x factor blocks (the edge remainder is dropped).
RgbImage shrink(const RgbImage& image, int factor);

// Frames side by side, left to right, separated by `gap` pixels of `gap_grey`.
// All frames must have the same size.
RgbImage side_by_side(const std::vector<RgbImage>& frames, int gap, std::uint8_t gap_grey);

}  // namespace evodyn
