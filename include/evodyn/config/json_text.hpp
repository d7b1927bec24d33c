#pragma once
// JSON text as evodyn's readers take it: nlohmann's parser throws out_of_range, not
// parse_error, for a number too large for a double (1e999), so every reader goes through here
// and both become one Error.
#include <nlohmann/json.hpp>
#include <string>

namespace evodyn {

// `context` opens the message, e.g. "run/checkpoint.json: corrupt checkpoint: ", which goes on
// "not valid JSON (byte N)" or "not valid JSON: number overflow parsing '1e999'".
nlohmann::json parse_json_text(const std::string& text, const std::string& context);

}  // namespace evodyn
