#pragma once
// GAucsd's reports (its measure.c): with option c it writes its statistics, and checks the
// budget and its stopping rules, only at the first generation boundary at or past each
// multiple of its report interval (in trials), so a run overshoots its budget by up to one
// interval rather than one generation.
#include <cstdint>
#include <optional>

namespace evodyn::ga {

// GAucsd's setup default for a budget: (floor(cbrt(total) + 0.5))^2 rounded to two
// significant digits, halves up (1,300 for 48,000 trials, 2,100 for 100,000).
std::int64_t default_report_interval(std::int64_t total_trials);

// The report a generation that took the trial count from `before` to `after` reached: the
// first multiple of `interval` above `before`, if `after` is at or past it.
std::optional<std::int64_t> report_reached(std::int64_t before, std::int64_t after, std::int64_t interval);

}  // namespace evodyn::ga
