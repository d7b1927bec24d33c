#include "evodyn/config/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "evodyn/base/error.hpp"
#include "evodyn/base/json_integer.hpp"

namespace evodyn {
namespace {

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::Bool: return "a boolean";
    case ValueType::Int: return "an integer";
    case ValueType::Double: return "a number";
    case ValueType::String: return "a string";
    case ValueType::DoubleList: return "a list of numbers";
  }
  return "?";
}

std::string format_number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Appends the numbers of a (possibly nested) TOML array; false if anything else is in it.
bool flatten_numbers(const toml::array& array, std::vector<double>& out) {
  for (const auto& node : array) {
    if (const auto* nested = node.as_array()) {
      if (!flatten_numbers(*nested, out)) return false;
    } else if (auto v = node.value<double>()) {
      out.push_back(*v);
    } else {
      return false;
    }
  }
  return true;
}

// Converts a TOML node to the type the key wants; nullopt when it cannot.
std::optional<Value> convert(const toml::node& node, ValueType type) {
  switch (type) {
    case ValueType::Bool:
      if (auto v = node.value_exact<bool>()) return Value{*v};
      break;
    case ValueType::Int:
      if (auto v = node.value_exact<int64_t>()) return Value{*v};
      break;
    case ValueType::Double:
      if (node.is_number()) return Value{*node.value<double>()};
      break;
    case ValueType::String:
      if (auto v = node.value_exact<std::string>()) return Value{*v};
      break;
    case ValueType::DoubleList:
      if (const auto* array = node.as_array()) {
        std::vector<double> values;
        if (flatten_numbers(*array, values)) return Value{std::move(values)};
      }
      break;
  }
  return std::nullopt;
}

void flatten_table(const toml::table& table, const std::string& prefix,
                   std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [key, node] : table) {
    std::string full = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table())
      flatten_table(*sub, full, out);
    else
      out.emplace_back(std::move(full), &node);
  }
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw Error(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                ": " + std::string(e.description()));
  }
}

}  // namespace

Schema& Schema::add(KeySpec spec) {
  for (auto& existing : keys_)
    if (existing.key == spec.key) {
      existing = std::move(spec);
      return *this;
    }
  keys_.push_back(std::move(spec));
  return *this;
}

const KeySpec* Schema::find(const std::string& key) const {
  for (const auto& spec : keys_)
    if (spec.key == key) return &spec;
  return nullptr;
}

Config::Config(Schema schema, std::string source) : schema_(std::move(schema)), source_(std::move(source)) {
  for (const auto& spec : schema_.keys()) values_[spec.key] = spec.default_value;
}

Config Config::defaults(const std::string& task_name, const SchemaFor& schema_for) {
  Config config(schema_for(task_name), "defaults");
  config.values_["task.name"] = task_name;
  return config;
}

Config Config::for_scoring() const {
  Config scoring = *this;
  for (const auto& spec : schema_.keys())
    if (spec.scoring_value) scoring.values_[spec.key] = *spec.scoring_value;
  return scoring;
}

Config Config::load_file(const std::string& path, const SchemaFor& schema_for) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open config file");
  std::ostringstream text;
  text << in.rdbuf();
  return from_toml_string(text.str(), path, schema_for);
}

Config Config::from_toml_string(const std::string& text, const std::string& source, const SchemaFor& schema_for) {
  const toml::table table = parse_toml(text, source);
  std::vector<std::pair<std::string, const toml::node*>> entries;
  flatten_table(table, "", entries);

  std::string task_name;
  for (const auto& [key, node] : entries)
    if (key == "task.name") {
      auto v = node->value_exact<std::string>();
      if (!v) throw Error(source + ": task.name: must be a string");
      task_name = *v;
    }
  if (task_name.empty()) throw Error(source + ": task.name: missing (the task this experiment runs)");

  Schema schema;
  try {
    schema = schema_for(task_name);
  } catch (const Error& e) {
    throw Error(source + ": task.name: " + e.what());
  }
  Config config(std::move(schema), source);
  for (const auto& [key, node] : entries) {
    const KeySpec* spec = config.schema_.find(key);
    if (!spec) throw Error(source + ": " + key + ": unknown key (evodyn info --keys lists them)");
    auto value = convert(*node, spec->type);
    if (!value) throw Error(source + ": " + key + ": must be " + type_name(spec->type));
    config.values_[key] = config.checked(*spec, std::move(*value));
  }
  return config;
}

Config Config::from_json(const nlohmann::json& j, const std::string& source, const SchemaFor& schema_for) {
  if (!j.is_object() || !j.contains("task.name") || !j["task.name"].is_string())
    throw Error(source + ": config: missing task.name");
  Schema schema;
  try {
    schema = schema_for(j["task.name"].get<std::string>());
  } catch (const Error& e) {
    throw Error(source + ": config: " + e.what());
  }
  Config config(std::move(schema), source);
  for (const auto& [key, node] : j.items()) {
    const KeySpec* spec = config.schema_.find(key);
    if (!spec) throw Error(source + ": config: " + key + ": unknown key");
    try {
      Value value;
      switch (spec->type) {
        case ValueType::Bool: value = node.get<bool>(); break;
        case ValueType::Int: value = json_integer<std::int64_t>(node); break;
        case ValueType::Double: value = node.get<double>(); break;
        case ValueType::String: value = node.get<std::string>(); break;
        case ValueType::DoubleList: value = node.get<std::vector<double>>(); break;
      }
      config.values_[key] = config.checked(*spec, std::move(value));
    } catch (const nlohmann::json::exception&) {
      throw Error(source + ": config: " + key + ": must be " + type_name(spec->type));
    }
  }
  for (const auto& spec : config.schema_.keys())
    if (spec.legacy_value && !j.contains(spec.key)) {
      config.values_[spec.key] = *spec.legacy_value;
      config.legacy_keys_.push_back(spec.key);
    }
  return config;
}

void Config::set_from_string(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set " + assignment + ": expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const KeySpec* spec = schema_.find(key);
  if (!spec) throw Error("--set " + key + ": unknown key (evodyn info --keys lists them)");
  if (key == "task.name") throw Error("--set task.name: the task is fixed by the config file");
  std::optional<Value> value;
  try {
    const toml::table parsed = toml::parse("v = " + text);
    value = convert(*parsed.get("v"), spec->type);
  } catch (const toml::parse_error&) {
  }
  if (!value && spec->type == ValueType::String) value = Value{text};
  if (!value) throw Error("--set " + key + ": '" + text + "' is not " + type_name(spec->type));
  values_[key] = checked(*spec, std::move(*value), "--set " + assignment);
  std::erase(legacy_keys_, key);
}

void Config::set(const std::string& key, Value value) {
  const KeySpec* spec = schema_.find(key);
  if (!spec) throw Error(source_ + ": " + key + ": unknown key");
  values_[key] = checked(*spec, std::move(value));
  std::erase(legacy_keys_, key);
}

Value Config::checked(const KeySpec& spec, Value value) const {
  return checked(spec, std::move(value), source_ + ": " + spec.key);
}

Value Config::checked(const KeySpec& spec, Value value, const std::string& origin) const {
  auto fail = [&](const std::string& why) { throw Error(origin + ": " + why); };
  auto check_range = [&](double x) {
    if (!std::isfinite(x)) fail("must be finite");
    if (x < spec.min || x > spec.max)
      fail("must be in [" + format_number(spec.min) + ", " + format_number(spec.max) + "], got " +
           format_number(x));
  };
  if (auto* i = std::get_if<std::int64_t>(&value)) check_range(static_cast<double>(*i));
  if (auto* d = std::get_if<double>(&value)) check_range(*d);
  if (auto* list = std::get_if<std::vector<double>>(&value))
    for (double x : *list) check_range(x);
  if (auto* s = std::get_if<std::string>(&value); s && !spec.choices.empty()) {
    bool ok = false;
    std::string allowed;
    for (const auto& c : spec.choices) {
      ok |= (c == *s);
      allowed += (allowed.empty() ? "" : ", ") + c;
    }
    if (!ok) fail("'" + *s + "' is not one of: " + allowed);
  }
  return value;
}

const Value& Config::at(const std::string& key, ValueType type) const {
  const KeySpec* spec = schema_.find(key);
  if (!spec || spec->type != type)
    throw std::logic_error("config key " + key + " read as " + type_name(type));
  return values_.at(key);
}

bool Config::get_bool(const std::string& key) const { return std::get<bool>(at(key, ValueType::Bool)); }
std::int64_t Config::get_int(const std::string& key) const {
  return std::get<std::int64_t>(at(key, ValueType::Int));
}
double Config::get_double(const std::string& key) const {
  return std::get<double>(at(key, ValueType::Double));
}
const std::string& Config::get_string(const std::string& key) const {
  return std::get<std::string>(at(key, ValueType::String));
}
const std::vector<double>& Config::get_list(const std::string& key) const {
  return std::get<std::vector<double>>(at(key, ValueType::DoubleList));
}

nlohmann::json Config::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& spec : schema_.keys())
    if (!spec.omitted_at_default || values_.at(spec.key) != spec.default_value)
      std::visit([&](const auto& v) { j[spec.key] = v; }, values_.at(spec.key));
  return j;
}

}  // namespace evodyn
