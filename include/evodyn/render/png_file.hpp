#pragma once
// PNG files through libpng's simplified API. Writing encodes in memory and renames
// into place, so a reader never sees half a frame.
#include <filesystem>

#include "evodyn/render/image.hpp"

namespace evodyn {

void write_png(const std::filesystem::path& path, const RgbImage& image);
// Reads any PNG as 8-bit RGB (alpha composited away); throws Error naming the file.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace evodyn
