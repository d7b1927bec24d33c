#pragma once
// Reflected binary Gray code, so that neighbouring parameter values differ in one bit.
#include <cstdint>

namespace evodyn {

constexpr std::uint32_t gray_encode(std::uint32_t binary) { return binary ^ (binary >> 1); }

constexpr std::uint32_t gray_decode(std::uint32_t gray) {
  std::uint32_t binary = gray;
  for (std::uint32_t shift = 1; shift < 32; shift <<= 1) binary ^= binary >> shift;
  return binary;
}

}  // namespace evodyn
