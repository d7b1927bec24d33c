#include "evodyn/genome/encoding.hpp"

#include "evodyn/base/error.hpp"
#include "evodyn/genome/gray.hpp"

namespace evodyn {

const char* to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::TimeConstant: return "time_constant";
    case ParamKind::Threshold: return "threshold";
    case ParamKind::Weight: return "weight";
    case ParamKind::InputWeight: return "input_weight";
    case ParamKind::BodyFeature: return "body_feature";
  }
  return "?";
}

const Interval& KindRanges::of(ParamKind kind) const {
  switch (kind) {
    case ParamKind::TimeConstant: return time_constant;
    case ParamKind::Threshold: return threshold;
    case ParamKind::Weight: return weight;
    case ParamKind::InputWeight: return input_weight;
    case ParamKind::BodyFeature: break;
  }
  throw Error("a body feature has no range of its kind: it needs its own");
}

const Interval& KindRanges::of(const ParamSpec& spec) const {
  if (spec.range) return *spec.range;
  if (spec.kind == ParamKind::BodyFeature) throw Error("parameter " + spec.name + ": a body feature needs its own range");
  return of(spec.kind);
}

Encoding::Encoding(std::vector<ParamSpec> params, int bits_per_param, const KindRanges& ranges, Grid grid)
    : params_(std::move(params)), bits_(bits_per_param), grid_(grid) {
  if (bits_ < 2 || bits_ > 30)
    throw Error("encoding.bits_per_parameter: must be in [2, 30], got " + std::to_string(bits_));
  intervals_.reserve(params_.size());
  for (const auto& p : params_) intervals_.push_back(ranges.of(p));
}

std::uint32_t Encoding::level(std::span<const std::uint8_t> bits, std::size_t p) const {
  std::uint32_t gray = 0;
  const std::uint8_t* b = bits.data() + p * bits_;
  for (int k = 0; k < bits_; ++k) gray = (gray << 1) | b[k];
  return gray_decode(gray);
}

void Encoding::set_level(std::span<std::uint8_t> bits, std::size_t p, std::uint32_t level) const {
  const std::uint32_t gray = gray_encode(level);
  std::uint8_t* b = bits.data() + p * bits_;
  for (int k = 0; k < bits_; ++k) b[k] = (gray >> (bits_ - 1 - k)) & 1u;
}

double Encoding::value(std::span<const std::uint8_t> bits, std::size_t p) const {
  // The number of steps the interval is divided into: 2^n on GAucsd's grid, 2^n - 1 when
  // the top level sits on hi.
  const std::uint32_t steps = grid_ == Grid::GAucsd ? 1u << bits_ : (1u << bits_) - 1u;
  const Interval& range = intervals_[p];
  return range.lo + (range.hi - range.lo) * (static_cast<double>(level(bits, p)) / static_cast<double>(steps));
}

std::vector<double> Encoding::decode(std::span<const std::uint8_t> bits) const {
  std::vector<double> out(params_.size());
  decode_into(bits, out);
  return out;
}

void Encoding::decode_into(std::span<const std::uint8_t> bits, std::span<double> out) const {
  if (bits.size() != bit_count())
    throw Error("genome has " + std::to_string(bits.size()) + " bits, the architecture needs " +
                std::to_string(bit_count()));
  for (std::size_t p = 0; p < params_.size(); ++p) out[p] = value(bits, p);
}

}  // namespace evodyn
