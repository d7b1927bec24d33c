#pragma once
// Experiment configuration: a flat set of dotted keys ("ga.mutation_rate") read
// from TOML, each declared in a Schema with its type, default, bounds and meaning.
// Unknown keys, wrong types and out-of-range values are errors naming the key.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace evodyn {

enum class ValueType { Bool, Int, Double, String, DoubleList };
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

struct KeySpec {
  std::string key;
  ValueType type;
  Value default_value;
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // allowed strings, empty = any
  // Set for settings that only shape evolution (such as trial-length jitter): the value a
  // genome is judged under once evolved (Config::for_scoring).
  std::optional<Value> scoring_value = std::nullopt;
  // Set for keys added after runs were first saved: the behaviour a saved config (best.json,
  // a checkpoint) that does not name the key was made under, so it still means what it meant.
  std::optional<Value> legacy_value = std::nullopt;
  // Set for keys that declare an optional feature (a body gene): saved (to_json, config.toml) only
  // when not at the default, so a config without the feature saves as it did before the key existed
  // and its runs stay comparable with the runs made then.
  bool omitted_at_default = false;
};

class Schema {
 public:
  Schema& add(KeySpec spec);
  const KeySpec* find(const std::string& key) const;
  const std::vector<KeySpec>& keys() const { return keys_; }

 private:
  std::vector<KeySpec> keys_;
};

// The schema of an experiment that runs the named task; throws Error when there is no such task.
// Loading an experiment picks the schema from the task's name, so the parser knows no tasks.
using SchemaFor = std::function<Schema(const std::string& task_name)>;

class Config {
 public:
  // Reads a TOML file; `source` in messages is the path as given.
  static Config load_file(const std::string& path, const SchemaFor& schema_for);
  static Config from_toml_string(const std::string& text, const std::string& source, const SchemaFor& schema_for);
  // A config saved by to_json() (best.json, checkpoints); a key it does not name takes its
  // legacy value if it has one (legacy_keys() lists them), else its default.
  static Config from_json(const nlohmann::json& j, const std::string& source, const SchemaFor& schema_for);
  // Defaults of every key for a task kind.
  static Config defaults(const std::string& task_name, const SchemaFor& schema_for);

  // KEY=VALUE with VALUE in TOML syntax (strings may be bare).
  void set_from_string(const std::string& assignment);
  void set(const std::string& key, Value value);

  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<double>& get_list(const std::string& key) const;

  const std::string& task_name() const { return get_string("task.name"); }
  const std::string& source() const { return source_; }
  // Keys the saved config this was read from did not name, holding their legacy value.
  const std::vector<std::string>& legacy_keys() const { return legacy_keys_; }
  const Schema& schema() const { return schema_; }
  nlohmann::json to_json() const;
  // This config with every evolution-only key at its scoring value: the task as the paper
  // measures it (`evodyn score` judges genomes this way).
  Config for_scoring() const;

 private:
  Config(Schema schema, std::string source);
  const Value& at(const std::string& key, ValueType type) const;
  Value checked(const KeySpec& spec, Value value) const;
  // `origin` names where the value came from in errors (the file, or "--set KEY=VALUE").
  Value checked(const KeySpec& spec, Value value, const std::string& origin) const;

  Schema schema_;
  std::string source_;
  std::map<std::string, Value> values_;
  std::vector<std::string> legacy_keys_;
};

}  // namespace evodyn
