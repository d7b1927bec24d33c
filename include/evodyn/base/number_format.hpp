#pragma once
// Numbers written to text outputs (CSV logs, TOML configs, plot data) in the
// shortest form that reads back to the same double, so files can be compared
// bit-for-bit and round-trip exactly.
#include <string>

namespace evodyn {

std::string format_shortest(double x);

}  // namespace evodyn
