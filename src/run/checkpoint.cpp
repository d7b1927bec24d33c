#include "evodyn/run/checkpoint.hpp"

#include "evodyn/base/read_file.hpp"
#include "evodyn/config/json_text.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

constexpr const char* kFormat = "evodyn-checkpoint";
constexpr int kVersion = 1;

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  const nlohmann::json j = {{"format", kFormat}, {"version", kVersion}, {"finished", c.finished},
                            {"seconds", c.seconds}, {"config", c.config}, {"history", to_json(c.history)},
                            {"zooms", to_json(c.zooms)}, {"ga", c.ga_state}, {"result", c.result},
                            {"fingerprint", c.fingerprint}, {"lineage", to_json(c.lineage)}};
  write_file_atomically(path, j.dump());
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw Error(path.string() + ": no checkpoint (is this a run folder?)");
  return parse_checkpoint(read_file(path), path.string());
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& source) {
  const nlohmann::json j = parse_json_text(text, source + ": corrupt checkpoint: ");
  // Compared as JSON values: a "format" or "version" of the wrong type is just a mismatch.
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    throw Error(source + ": not an evodyn checkpoint");
  if (!j.contains("version") || j["version"] != kVersion)
    throw Error(source + ": checkpoint version " + j.value("version", nlohmann::json()).dump() +
                " is not the supported version " + std::to_string(kVersion));
  Checkpoint c;
  try {
    c.finished = j.at("finished").get<bool>();
    c.seconds = j.at("seconds").get<double>();
    c.config = j.at("config");
    c.history = log_rows_from_json(j.at("history"));
    c.zooms = zooms_from_json(j.at("zooms"));
    c.ga_state = j.at("ga");
    c.result = j.at("result");
    c.fingerprint = j.value("fingerprint", std::string());
    if (j.contains("lineage")) c.lineage = lineage_from_json(j["lineage"]);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": corrupt checkpoint: " + e.what());
  }
  return c;
}

}  // namespace evodyn
