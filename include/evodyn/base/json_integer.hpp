#pragma once
// A JSON integer read as T. nlohmann's get<T>() casts a float (3e49) or an integer out of T's
// range unchecked, undefined behaviour for the float: every reader of a file a user hands evodyn
// takes integers through here, which throws nlohmann's type_error instead, so the reader's own
// catch turns it into its one-line message.
#include <concepts>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <utility>

namespace evodyn {

template <std::integral T>
T json_integer(const nlohmann::json& node) {
  if (node.is_number_unsigned()) {
    const auto value = node.get<std::uint64_t>();
    if (std::in_range<T>(value)) return static_cast<T>(value);
  } else if (node.is_number_integer()) {
    const auto value = node.get<std::int64_t>();
    if (std::in_range<T>(value)) return static_cast<T>(value);
  }
  throw nlohmann::json::type_error::create(302, "expected an integer within range, got " + node.dump(), &node);
}

}  // namespace evodyn
