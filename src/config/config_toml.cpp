#include "evodyn/config/config_toml.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "evodyn/base/number_format.hpp"

namespace evodyn {
namespace {

std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A TOML float needs a fraction or an exponent, or it reads back as an integer.
std::string toml_float(double x) {
  std::string s = format_shortest(x);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

struct TomlValue {
  std::string operator()(bool b) const { return b ? "true" : "false"; }
  std::string operator()(std::int64_t i) const { return std::to_string(i); }
  std::string operator()(double d) const { return toml_float(d); }
  std::string operator()(const std::string& s) const { return toml_string(s); }
  std::string operator()(const std::vector<double>& list) const {
    std::string out = "[";
    for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + toml_float(list[i]);
    return out + "]";
  }
};

Value value_of(const Config& config, const KeySpec& spec) {
  switch (spec.type) {
    case ValueType::Bool: return config.get_bool(spec.key);
    case ValueType::Int: return config.get_int(spec.key);
    case ValueType::Double: return config.get_double(spec.key);
    case ValueType::String: return config.get_string(spec.key);
    case ValueType::DoubleList: return config.get_list(spec.key);
  }
  return {};
}

}  // namespace

std::string config_to_toml(const Config& config) {
  // One [section] per first key component, in schema order, each key with its doc as a comment.
  std::vector<std::string> order;
  std::map<std::string, std::string> sections;
  for (const KeySpec& spec : config.schema().keys()) {
    if (spec.omitted_at_default && value_of(config, spec) == spec.default_value) continue;
    const auto dot = spec.key.find('.');
    const std::string section = spec.key.substr(0, dot);
    if (!sections.count(section)) order.push_back(section);
    std::string doc = spec.doc;
    std::replace(doc.begin(), doc.end(), '\n', ' ');
    std::string& text = sections[section];
    text += "# ";
    text += doc;
    text += '\n';
    text += spec.key.substr(dot + 1);
    text += " = ";
    text += std::visit(TomlValue{}, value_of(config, spec));
    text += '\n';
  }
  std::string out;
  for (const auto& section : order) {
    if (!out.empty()) out += '\n';
    out += '[';
    out += section;
    out += "]\n";
    out += sections[section];
  }
  return out;
}

}  // namespace evodyn
