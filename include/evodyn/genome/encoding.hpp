#pragma once
// The map from a bit string to real parameters: each parameter owns a fixed number
// of Gray-coded bits (most significant first) whose level is mapped linearly onto its
// interval, on one of two grids. Intervals start at the range of the parameter's kind (or its
// own range, for a feature of the body) and are narrowed by Dynamic Parameter Encoding during a run.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace evodyn {

using Bits = std::vector<std::uint8_t>;  // one 0/1 value per locus

// BodyFeature: a feature of the body evolved with its controller (a body gene); it has its own range.
enum class ParamKind { TimeConstant, Threshold, Weight, InputWeight, BodyFeature };
const char* to_string(ParamKind kind);

// Where the 2^n levels of an n-bit parameter sit in its interval [lo, hi].
//   GAucsd:    lo + (hi - lo) * level / 2^n, the lower ends of 2^n equal subintervals (hi is
//              never reached; 0 is a grid point of a symmetric range). DPE's halves are unions
//              of these subintervals, so a zoom keeps every value on the grid (GAucsd's decoding).
//   Inclusive: lo + (hi - lo) * level / (2^n - 1), both ends included (evodyn's first grid,
//              kept so that genomes evolved on it decode as they were evolved).
enum class Grid { GAucsd, Inclusive };

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
  bool operator==(const Interval&) const = default;
};

struct ParamSpec {
  std::string name;  // e.g. "tau[sensor]", "w[inter->motor]", "body.leg_length"
  ParamKind kind;
  std::optional<Interval> range = std::nullopt;  // a body feature's own range; unset: its kind's
};

// Ranges of each parameter kind (the Appendix's defaults).
struct KindRanges {
  Interval time_constant{0.5, 5.0};
  Interval threshold{-4.0, 4.0};
  Interval weight{-16.0, 16.0};
  Interval input_weight{-16.0, 16.0};
  const Interval& of(ParamKind kind) const;
  // The parameter's own range if it has one, else its kind's; Error for a body feature without one.
  const Interval& of(const ParamSpec& spec) const;
};

class Encoding {
 public:
  Encoding() = default;
  Encoding(std::vector<ParamSpec> params, int bits_per_param, const KindRanges& ranges, Grid grid);

  int bits_per_param() const { return bits_; }
  Grid grid() const { return grid_; }
  std::size_t param_count() const { return params_.size(); }
  std::size_t bit_count() const { return params_.size() * static_cast<std::size_t>(bits_); }
  const std::vector<ParamSpec>& params() const { return params_; }
  const std::vector<Interval>& intervals() const { return intervals_; }
  std::vector<Interval>& intervals() { return intervals_; }

  // Integer level of parameter p (0 .. 2^bits - 1), Gray-decoded.
  std::uint32_t level(std::span<const std::uint8_t> bits, std::size_t p) const;
  void set_level(std::span<std::uint8_t> bits, std::size_t p, std::uint32_t level) const;
  double value(std::span<const std::uint8_t> bits, std::size_t p) const;
  std::vector<double> decode(std::span<const std::uint8_t> bits) const;
  void decode_into(std::span<const std::uint8_t> bits, std::span<double> out) const;

 private:
  std::vector<ParamSpec> params_;
  std::vector<Interval> intervals_;
  int bits_ = 4;
  Grid grid_ = Grid::GAucsd;
};

}  // namespace evodyn
