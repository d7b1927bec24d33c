#include "evodyn/base/number_format.hpp"

#include <charconv>

namespace evodyn {

std::string format_shortest(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace evodyn
