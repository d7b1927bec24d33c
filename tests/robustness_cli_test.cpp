// Every input of the CLI, in each bad form listed in docs/ROBUSTNESS.md, is refused
// through the real binary with a non-zero exit, exactly one line on stderr naming the
// file or key at fault, and nothing half-written left behind.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;
using nlohmann::json;

const fs::path kSource(EVODYN_SOURCE_DIR);
const std::string kDejong = (kSource / "configs" / "dejong_f1.toml").string();
const std::string kChemotaxis = (kSource / "configs" / "chemotaxis.toml").string();
const std::string kWalker = (kSource / "configs" / "walker_quick.toml").string();

class Robustness : public evodyn::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // The binary inherits this working folder: MuJoCo's default handlers would write MUJOCO_LOG.TXT here.
    previous_dir_ = fs::current_path();
    fs::current_path(root_);
  }
  void TearDown() override {
    EXPECT_FALSE(fs::exists(root_ / "MUJOCO_LOG.TXT"));
    fs::current_path(previous_dir_);
    CliTest::TearDown();
  }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = root_ / name;
    evodyn::write_file_atomically(p, text);
    return p;
  }

  // Runs `args`, which must fail with one line "evodyn: error: ..." naming every one of `names`.
  void expect_rejected(const std::string& label, const std::vector<std::string>& args,
                       const std::vector<std::string>& names) {
    const CliOutcome o = run(args);
    EXPECT_GT(o.status, 0) << label << ": must exit non-zero, not crash";
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << label << ": " << o.err;
    EXPECT_TRUE(!o.err.empty() && o.err.back() == '\n') << label << ": " << o.err;
    EXPECT_EQ(o.err.rfind("evodyn: error: ", 0), 0u) << label << ": " << o.err;
    for (const auto& name : names) EXPECT_NE(o.err.find(name), std::string::npos) << label << ": " << o.err;
    EXPECT_EQ(o.out.find("Press Enter"), std::string::npos) << label;
  }

  // A refused command leaves no run folder, or one without results or temporaries.
  void expect_no_output(const std::string& label, const fs::path& dir) {
    if (!fs::exists(dir)) return;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      EXPECT_NE(entry.path().extension(), ".tmp") << label << ": " << entry.path();
      EXPECT_NE(entry.path().filename(), "best.json") << label;
      EXPECT_NE(entry.path().filename(), "checkpoint.json") << label;
    }
  }

  std::vector<std::string> evolve(const std::string& config, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"evolve", "--config", config, "--out", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  // A short De Jong run paused after two generations: a real checkpoint and best.json.
  fs::path paused_run() {
    const fs::path dir = root_ / "paused";
    const CliOutcome o = run(evolve(kDejong, dir, {"--set", "ga.population_size=20", "--pause-after", "2"}));
    EXPECT_EQ(o.status, 0) << o.err;
    return dir;
  }

  fs::path previous_dir_;
};

const std::string kBrokenXml = "<mujoco><worldbody><body><geom size=\"1\"></body></worldbody></mujoco>";
const std::string kUnknownElement = "<mujoco><worldbody><blob/></worldbody></mujoco>";
const std::string kBadReference =
    "<mujoco><worldbody><body><joint name=\"j\"/><geom size=\"1\"/></body></worldbody>"
    "<actuator><motor joint=\"nowhere\"/></actuator></mujoco>";
const std::string kLegless = "<mujoco><worldbody><body name=\"torso\"><freejoint/><geom size=\"1\"/></body></worldbody></mujoco>";

TEST_F(Robustness, BadModelsAreRefusedNamingTheFile) {
  const fs::path broken = write("broken.xml", kBrokenXml);
  const fs::path unknown = write("unknown.xml", kUnknownElement);
  const fs::path reference = write("reference.xml", kBadReference);
  const fs::path legless = write("legless.xml", kLegless);
  const fs::path out = root_ / "run";
  for (const fs::path& model : {broken, unknown, reference}) {
    expect_rejected("--model " + model.filename().string(), evolve(kChemotaxis, out, {"--model", model.string()}),
                    {model.string()});
    expect_no_output("--model", out);
    expect_rejected("--set task.model", evolve(kChemotaxis, out, {"--set", "task.model=" + model.string()}),
                    {model.string()});
    expect_no_output("--set task.model", out);
  }
  expect_rejected("missing model", evolve(kChemotaxis, out, {"--model", "missing.xml"}), {"missing.xml", "not found"});
  expect_rejected("walker on a legless body", evolve(kWalker, out, {"--model", legless.string()}), {legless.string()});
  expect_no_output("walker", out);

  const fs::path body = root_ / "body.xml";
  for (const fs::path& from : {broken, legless})
    expect_rejected("body --from " + from.filename().string(), {"body", "--from", from.string(), "--out", body.string()},
                    {from.string()});
  expect_rejected("body --from missing", {"body", "--from", "missing.xml", "--out", body.string()}, {"missing.xml"});
  EXPECT_FALSE(fs::exists(body));
  EXPECT_FALSE(fs::exists(body.string() + ".tmp"));
}

TEST_F(Robustness, BadConfigFilesAreRefusedNamingFileAndKey) {
  const std::string good = evodyn::read_file(kDejong);
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"syntax error", "[task]\nname = \"dejong_f1\"\n[ga\n", ".toml:3:"},
      {"unknown key", good + "\n[extra]\nflavour = 1\n", "extra.flavour"},
      {"wrong type", "[task]\nname = \"dejong_f1\"\n[ga]\npopulation_size = \"many\"\n", "ga.population_size"},
      {"out of range", "[task]\nname = \"dejong_f1\"\n[ga]\nmutation_rate = 2.0\n", "ga.mutation_rate"},
      {"missing task.name", "[ga]\npopulation_size = 10\n", "task.name"},
      {"unknown task", "[task]\nname = \"juggling\"\n", "juggling"},
      {"list of wrong length", "[task]\nname = \"chemotaxis\"\n[encoding]\nweight_range = [1.0]\n",
       "encoding.weight_range"},
      {"non-finite number", "[task]\nname = \"dejong_f1\"\n[ga]\nmutation_rate = nan\n", "ga.mutation_rate"},
  };
  int n = 0;
  for (const auto& [label, text, key] : cases) {
    const fs::path named = write("case" + std::to_string(n++) + ".toml", text);
    const fs::path out = root_ / ("run" + std::to_string(n));
    expect_rejected("config: " + label, evolve(named.string(), out), {named.string(), key});
    expect_no_output(label, out);
    expect_rejected("info: " + label, {"info", "--config", named.string()}, {named.string(), key});
  }
  expect_rejected("config not found", evolve((root_ / "absent.toml").string(), root_ / "r"), {"absent.toml"});
}

TEST_F(Robustness, BadSetAssignmentsAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ga.population_size", "--set ga.population_size"},      // no '='
      {"ga.flavour=3", "ga.flavour"},                          // unknown key
      {"ga.population_size=abc", "ga.population_size"},        // not a number
      {"ga.population_size=12.5", "ga.population_size"},       // not an integer
      {"ga.mutation_rate=-1", "--set ga.mutation_rate=-1"},   // out of range
      {"encoding.weight_range=[1,2,3]", "encoding.weight_range"},  // list of wrong length
      {"encoding.grid=exclusive", "encoding.grid"},            // not one of the grids
      {"task.name=dejong_f2", "task.name"},                    // the task is the config's
  };
  for (const auto& [assignment, key] : cases) {
    const fs::path out = root_ / "run";
    // De Jong's functions fix their domain; the chemotaxis task takes any weight range.
    const std::string& config = assignment.starts_with("encoding.") ? kChemotaxis : kDejong;
    expect_rejected("--set " + assignment, evolve(config, out, {"--set", assignment}), {key});
    expect_no_output("--set " + assignment, out);
  }
}

TEST_F(Robustness, BadGenomeFilesAreRefusedNamingTheFile) {
  const json best = json::parse(evodyn::read_file(paused_run() / "best.json"));
  auto edited = [&](auto edit) {
    json j = best;
    edit(j);
    return j.dump();
  };
  // nlohmann throws out_of_range, not parse_error, for a number beyond a double (found by checkpoint_fuzz).
  std::string huge_fitness = edited([](json& j) { j["fitness"] = 1; });
  const std::string fitness_one = "\"fitness\":1,";
  huge_fitness.replace(huge_fitness.find(fitness_one), fitness_one.size(), "\"fitness\":1e999,");
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"not JSON", "{\"bits\": \"0101\"", "not valid JSON"},
      {"not an object", "[1, 2, 3]", "not a genome file"},
      {"wrong parameter count", edited([](json& j) { j["parameters"].push_back(0.5); }), "parameters"},
      {"wrong bit count", edited([](json& j) { j["bits"] = j["bits"].get<std::string>() + "01"; }), "bits"},
      {"bits with other characters", edited([](json& j) { j["bits"] = std::string(30, '2'); }), "bits"},
      {"missing config", edited([](json& j) { j.erase("config"); }), "config"},
      {"missing parameters", edited([](json& j) { j.erase("parameters"); }), "parameters"},
      {"field of the wrong type", edited([](json& j) { j["fitness"] = "good"; }), "malformed"},
      {"config inside invalid", edited([](json& j) { j["config"]["ga.mutation_rate"] = 5; }), "ga.mutation_rate"},
      {"config of an unknown task", edited([](json& j) { j["config"]["task.name"] = "juggling"; }), "juggling"},
      {"number too large for a double", huge_fitness, "number overflow"},
  };
  int n = 0;
  for (const auto& [label, text, what] : cases) {
    const fs::path genome = write("genome" + std::to_string(n++) + ".json", text);
    const fs::path out = root_ / "replay";
    expect_rejected("genome: " + label, {"replay", "--genome", genome.string(), "--out", out.string()},
                    {genome.string(), what});
    EXPECT_FALSE(fs::exists(out)) << label << ": nothing is written for a refused genome";
  }
  expect_rejected("genome not found", {"replay", "--genome", "absent.json", "--out", (root_ / "o").string()},
                  {"absent.json"});
}

TEST_F(Robustness, BadCheckpointsAreRefusedNamingTheFile) {
  const fs::path dir = paused_run();
  const fs::path checkpoint = dir / "checkpoint.json";
  const std::string text = evodyn::read_file(checkpoint);
  const json good = json::parse(text);
  auto edited = [&](auto edit) {
    json j = good;
    edit(j);
    return j.dump();
  };
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"truncated", text.substr(0, text.size() / 2), "not valid JSON"},
      {"empty", "", "not valid JSON"},
      {"not JSON", "\x7f" "ELF\x02\x01", "not valid JSON"},
      {"not a checkpoint", "[1, 2, 3]", "not an evodyn checkpoint"},
      {"wrong version", edited([](json& j) { j["version"] = 99; }), "version"},
      {"version of the wrong type", edited([](json& j) { j["version"] = "1"; }), "version"},
      {"missing field", edited([](json& j) { j.erase("history"); }), "history"},
      {"wrong shape: history rows", edited([](json& j) { j["history"][0] = json::array({1, 2}); }), "corrupt"},
      {"wrong shape: GA population", edited([](json& j) { j["ga"]["population"] = json::array(); }), "GA state"},
      {"mismatching config", edited([](json& j) { j["config"]["encoding.bits_per_parameter"] = 8; }), "GA state"},
      {"invalid config", edited([](json& j) { j["config"]["ga.population_size"] = -3; }), "ga.population_size"},
      {"number too large for a double", "{\"format\": \"evodyn-checkpoint\", \"seconds\": 4.8e999}", "number overflow"},
      // A float beyond any integer where an integer belongs was cast unchecked (found by checkpoint_fuzz).
      {"float for an integer key", edited([](json& j) { j["config"]["ga.population_size"] = 3e49; }),
       "ga.population_size: must be an integer"},
      {"float for a generation", edited([](json& j) { j["lineage"][0]["generation"] = 3e49; }), "corrupt"},
      {"float for the GA's trials", edited([](json& j) { j["ga"]["trials"] = -3e49; }), "GA state"},
      {"integer beyond int64", edited([](json& j) { j["ga"]["generation"] = 18446744073709551615u; }), "GA state"},
  };
  const std::string log = evodyn::read_file(dir / "log.csv");
  for (const auto& [label, bad, what] : cases) {
    evodyn::write_file_atomically(checkpoint, bad);
    expect_rejected("checkpoint: " + label, {"evolve", "--resume", dir.string(), "--quiet"}, {checkpoint.string(), what});
    EXPECT_EQ(evodyn::read_file(dir / "log.csv"), log) << label << ": a refused resume changes nothing";
    EXPECT_EQ(evodyn::read_file(checkpoint), bad) << label;
  }
  expect_rejected("no checkpoint", {"evolve", "--resume", (root_ / "nowhere").string()}, {"checkpoint.json"});
}

TEST_F(Robustness, BadCommandLinesAreRefusedInOneLine) {
  const fs::path out = root_ / "run";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--flavour", evolve(kDejong, out, {"--flavour", "3"})},            // unknown option
      {"--genome", {"replay", "--out", out.string()}},                  // missing required option
      {"--seed", evolve(kDejong, out, {"--seed", "abc"})},             // not a number
      {"--threads", evolve(kDejong, out, {"--threads", "two"})},
      {"--pause-after", evolve(kDejong, out, {"--pause-after", "-4"})},  // negative count
      {"juggle: unknown command", {"juggle"}},                          // unknown subcommand
      {"--config", {"evolve", "--out", out.string()}},                  // neither --config nor --resume
      {"--resume", {"evolve", "--resume", out.string(), "--seed", "3"}},  // config options on resume
  };
  for (const auto& [name, args] : cases) {
    expect_rejected("command line: " + name, args, {name});
    expect_no_output(name, out);
  }
}

TEST_F(Robustness, BadScoreRequestsAreRefusedInOneLine) {
  const std::string genome = (paused_run() / "best.json").string();
  const std::string absent = (root_ / "absent.json").string();
  expect_rejected("score: genome missing", {"score", "--genome", absent}, {absent});
  expect_rejected("score: no draws", {"score", "--genome", genome, "--draws", "0"}, {"--draws"});
  expect_rejected("score: unknown key", {"score", "--genome", genome, "--set", "task.no_such_key=1"},
                  {"task.no_such_key"});
}

TEST_F(Robustness, AnUnwritableOutputFolderIsRefusedNamingIt) {
  const fs::path file = write("plain_file", "not a folder");
  const fs::path inside = file / "run";
  expect_rejected("evolve --out under a file", evolve(kDejong, inside), {inside.string()});
  const fs::path genome = paused_run() / "best.json";
  expect_rejected("replay --out under a file", {"replay", "--genome", genome.string(), "--out", inside.string()},
                  {inside.string()});
  expect_rejected("body --out under a file", {"body", "--out", inside.string()}, {inside.string()});
}

}  // namespace
