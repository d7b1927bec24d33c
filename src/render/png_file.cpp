#include "evodyn/render/png_file.hpp"

#include <png.h>

#include <string>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/error.hpp"

namespace evodyn {

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  header.width = static_cast<png_uint_32>(image.width);
  header.height = static_cast<png_uint_32>(image.height);
  header.format = PNG_FORMAT_RGB;
  // Frame dumps are written by the thousand: trade a little size for speed.
  header.flags = PNG_IMAGE_FLAG_FAST;
  const png_int_32 stride = image.width * 3;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&header, nullptr, &size, 0, image.pixels.data(), stride, nullptr))
    throw Error(path.string() + ": PNG encoding failed: " + header.message);
  std::string encoded(size, '\0');
  if (!png_image_write_to_memory(&header, encoded.data(), &size, 0, image.pixels.data(), stride, nullptr))
    throw Error(path.string() + ": PNG encoding failed: " + header.message);
  encoded.resize(size);
  write_file_atomically(path, encoded);
}

RgbImage read_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size()))
    throw Error(path.string() + ": not a readable PNG file: " + header.message);
  header.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (!png_image_finish_read(&header, nullptr, image.pixels.data(), image.width * 3, nullptr)) {
    png_image_free(&header);
    throw Error(path.string() + ": corrupt PNG file: " + header.message);
  }
  return image;
}

}  // namespace evodyn
