#include "evodyn/ga/reports.hpp"

#include <cmath>

namespace evodyn::ga {

std::int64_t default_report_interval(std::int64_t total_trials) {
  const auto root = static_cast<std::int64_t>(std::cbrt(static_cast<double>(total_trials)) + 0.5);
  const std::int64_t interval = root * root;
  std::int64_t unit = 1;
  while (interval / unit >= 100) unit *= 10;
  return (interval + unit / 2) / unit * unit;
}

std::optional<std::int64_t> report_reached(std::int64_t before, std::int64_t after, std::int64_t interval) {
  const std::int64_t report = (before / interval + 1) * interval;
  if (after < report) return std::nullopt;
  return report;
}

}  // namespace evodyn::ga
