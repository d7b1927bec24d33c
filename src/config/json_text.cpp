#include "evodyn/config/json_text.hpp"

#include "evodyn/base/error.hpp"

namespace evodyn {

nlohmann::json parse_json_text(const std::string& text, const std::string& context) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(context + "not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'": the part after the tag.
    const std::string what = e.what();
    const auto tag_end = what.find("] ");
    throw Error(context + "not valid JSON: " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

}  // namespace evodyn
