// A chemotaxis genome with body genes runs on its own body: the template MJCF with the sensor and
// motor sites moved to where the genes say, compiled once per gene values, simulated without its
// display-only geoms and shown whole; the agent senses at the moved sensors and turns by the
// moved motors, and a body that cannot be built is the worst error, counted as diverged.
#include <gtest/gtest.h>

#include <cmath>

#include "evodyn/eval/evaluator.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"
#include "support/body_gene_configs.hpp"
#include "support/random_params.hpp"

namespace evodyn {
namespace {

const double* site(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name);
  EXPECT_GE(id, 0) << name;
  return m->site_pos + 3 * id;
}

int display_geoms(const mjModel* m) {
  int count = 0;
  for (int g = 0; g < m->ngeom; ++g) count += m->geom_group[g] == kDisplayGeomGroup;
  return count;
}

// A network of the bilateral architecture with the body genes given.
std::vector<double> genome_with(const ChemotaxisModel& model, std::uint64_t seed, double angle, double offset) {
  auto params = testing::random_params(model.parameters(), seed);
  params[24] = angle;
  params[25] = offset;
  return params;
}

TEST(ChemotaxisGenomeBody, TheGenesMoveTheSitesOfTheCompiledBody) {
  const ChemotaxisModel model(testing::chemotaxis_with_body_genes());
  const auto body = model.genome_bodies()->body(std::vector<double>{0.5, 2.0});
  const mjModel* m = body->simulation.get();
  const double r = 5.0;  // the shipped sensors sit on the rim of the 5 px body
  EXPECT_NEAR(site(m, "sensor_left")[0], r * std::cos(0.5), 1e-12);
  EXPECT_NEAR(site(m, "sensor_left")[1], r * std::sin(0.5), 1e-12);
  EXPECT_NEAR(site(m, "sensor_right")[0], r * std::cos(0.5), 1e-12);
  EXPECT_NEAR(site(m, "sensor_right")[1], -r * std::sin(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(site(m, "sensor_left")[2], 1.0) << "the height is kept";
  EXPECT_DOUBLE_EQ(site(m, "motor_left")[1], 2.0);
  EXPECT_DOUBLE_EQ(site(m, "motor_right")[1], -2.0);
  EXPECT_DOUBLE_EQ(site(m, "motor_left")[0], 0.0);
  EXPECT_DOUBLE_EQ(site(m, "sensor_front")[0], 5.0) << "a site no gene names stays";
  // Simulated as the template is: without its display-only geoms, everything else alike.
  const mjModel* t = model.simulation_model();
  EXPECT_EQ(display_geoms(m), 0);
  EXPECT_EQ(m->ngeom, t->ngeom);
  EXPECT_EQ(m->nsite, t->nsite);
  EXPECT_EQ(mj_name2id(m, mjOBJ_SITE, "sensor_left"), model.sensor_site_ids()[0]) << "the template's site ids hold";
  EXPECT_NEAR(site(t, "sensor_left")[1], r * std::sin(0.7853981634), 1e-6) << "the model keeps the template";
  // Observers see it whole.
  const SharedModel shown = model.genome_bodies()->display_model(std::vector<double>{0.5, 2.0});
  EXPECT_GT(display_geoms(shown.get()), 0);
  EXPECT_NEAR(site(shown.get(), "sensor_left")[1], r * std::sin(0.5), 1e-12);
}

TEST(ChemotaxisGenomeBody, IdenticalGenesCompileOnce) {
  const ChemotaxisModel model(testing::chemotaxis_with_body_genes());
  const ChemotaxisGenomeBodies& bodies = *model.genome_bodies();
  const std::size_t before = mjcf_compilations();
  const auto first = bodies.body(std::vector<double>{0.5, 2.0});
  const auto again = bodies.body(std::vector<double>{0.5, 2.0});
  const auto other = bodies.body(std::vector<double>{0.5, 3.0});
  EXPECT_EQ(first, again) << "the same compiled body";
  EXPECT_NE(first, other);
  EXPECT_EQ(mjcf_compilations() - before, 2u);
  EXPECT_EQ(bodies.counts().built, 2u);
  EXPECT_EQ(bodies.counts().reused, 1u);
  EXPECT_EQ(model.progress_note().rfind("bodies 2 built, 1 cached (33.3%), ", 0), 0u) << model.progress_note();
  EXPECT_EQ(model.progress_note().rfind("bodies 0 built, 0 cached (0.0%), ", 0), 0u) << model.progress_note();
  // An episode moving between genomes of one body compiles nothing more.
  ChemotaxisEpisode episode(model);
  const std::size_t episodes_before = mjcf_compilations();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    episode.evaluate(genome_with(model, seed, 0.5, 2.0), rng);
  }
  EXPECT_EQ(mjcf_compilations(), episodes_before);
}

TEST(ChemotaxisGenomeBody, TheAgentSensesAtTheMovedSensors) {
  const ChemotaxisModel model(testing::chemotaxis_with_body_genes());
  ChemotaxisAgent agent(model);
  agent.set_parameters(genome_with(model, 3, 1.2, 4.0));
  const ChemotaxisStart start{100.0, -50.0, 0.3};
  agent.reset(start, std::vector<double>(model.layout().neurons, 0.0));
  agent.step();
  // A step senses before it moves: at the start pose, on the rim at +-1.2 rad of the heading.
  for (const auto& [k, side] : {std::pair{0, 1.0}, std::pair{1, -1.0}}) {
    const double a = start.heading + side * 1.2;
    const double x = start.x + 5.0 * std::cos(a), y = start.y + 5.0 * std::sin(a);
    EXPECT_NEAR(agent.sensor_intensity(k), model.field().intensity(x, y), 1e-9 * model.field().intensity(x, y)) << k;
  }
  EXPECT_DOUBLE_EQ(site(agent.model(), "motor_left")[1], 4.0);
}

// A single-sensor network that holds one motor full on (huge thresholds saturate the sigmoid).
std::vector<double> one_motor_on(double offset) {
  const int n = 5;
  std::vector<double> p(2 * n + n * n, 0.0);
  for (int i = 0; i < n; ++i) p[i] = 1.0;
  p[n + 1] = 1000.0;   // left motor off
  p[n + 2] = -1000.0;  // right motor on
  p.push_back(offset);
  return p;
}

TEST(ChemotaxisGenomeBody, TheMotorOffsetIsTheLeverArmOfTurning) {
  const ChemotaxisModel model(testing::config_from_toml(
      "[task]\nname = \"chemotaxis\"\narchitecture = \"single5\"\n[body.genes]\nmotor_offset = [1.0, 5.0]\n", "x.toml"));
  ChemotaxisAgent agent(model);
  const mjModel* t = model.simulation_model();
  for (const double offset : {1.5, 4.0}) {
    agent.set_parameters(one_motor_on(offset));
    agent.reset({0, 0, 0}, std::vector<double>(5, 0.0));
    for (int s = 0; s < 3; ++s) agent.step();
    const double turn_rate = t->actuator_gear[0] * offset / t->dof_damping[2];
    EXPECT_NEAR(agent.turn_rate(), turn_rate, 1e-3 * turn_rate) << offset;
  }
}

TEST(ChemotaxisGenomeBody, TheGenesAreTheBodyTheEpisodeScoresAndShows) {
  const Config config = testing::chemotaxis_with_body_genes();
  const ChemotaxisModel model(config);
  ChemotaxisEpisode episode(model);
  // A network that moves: one that stays put scores alike on any body.
  std::vector<double> a;
  double error_a = 0.0, error_b = 0.0;
  for (std::uint64_t seed = 1; seed < 100 && a.empty(); ++seed) {
    a = genome_with(model, seed, 0.4, 1.5);
    const auto b = genome_with(model, seed, 1.4, 4.5);
    Rng ra(7), rb(7);
    error_a = episode.evaluate(a, ra);
    error_b = episode.evaluate(b, rb);
    if (error_a == error_b) a.clear();
  }
  ASSERT_FALSE(a.empty());
  Rng again(7);
  EXPECT_EQ(episode.evaluate(a, again), error_a) << "back on the cached body, the same error";
  const ChemotaxisModel fresh(config);
  ChemotaxisEpisode fresh_episode(fresh);
  Rng fresh_rng(7);
  EXPECT_EQ(fresh_episode.evaluate(a, fresh_rng), error_a) << "a cached body scores as a fresh compilation";

  struct SiteWatcher : StepObserver {
    std::vector<double> sensor_y;
    int display_geoms_seen = 0;
    void on_step(const mjModel_* m, const mjData_*, double) override {
      sensor_y.push_back(site(m, "sensor_left")[1]);
      display_geoms_seen = display_geoms(m);
    }
  } watcher;
  Rng play_rng(7);
  episode.play(a, play_rng, 1, watcher);
  ASSERT_FALSE(watcher.sensor_y.empty());
  EXPECT_NEAR(watcher.sensor_y.front(), 5.0 * std::sin(0.4), 1e-12) << "observers see the genome's body";
  EXPECT_GT(watcher.display_geoms_seen, 0) << "whole";
}

TEST(ChemotaxisGenomeBody, AGenomeWhoseBodyFailsGetsTheWorstErrorAndIsCounted) {
  const auto model = std::make_shared<const ChemotaxisModel>(testing::chemotaxis_with_body_genes());
  std::vector<std::vector<double>> genomes;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) genomes.push_back(genome_with(*model, seed, 0.6, 3.0));
  // No decoded gene leaves its range: the value is set directly, as a body that failed inside a
  // range would be.
  genomes[1][25] = -1.0;
  const BatchResult result = make_evaluator(model, 2)->evaluate(genomes, std::vector<std::uint64_t>{11, 12, 13});
  EXPECT_EQ(result.diverged, 1u);
  EXPECT_EQ(result.errors[1], model->worst_error());
  EXPECT_LT(result.errors[0], model->worst_error());
  ChemotaxisAgent agent(*model);
  try {
    agent.set_parameters(genomes[1]);
    ADD_FAILURE() << "the body was built";
  } catch (const EpisodeDiverged& e) {
    EXPECT_EQ(std::string(e.what()), "chemotaxis.xml with body genes sensor_angle 0.6, motor_offset -1: motor_offset: "
                                     "must be a positive number, got -1");
  }
  // Past the rim, which no declared range reaches either.
  auto beyond = genomes[0];
  beyond[25] = 7.0;
  try {
    agent.set_parameters(beyond);
    ADD_FAILURE() << "the body was built";
  } catch (const EpisodeDiverged& e) {
    EXPECT_EQ(std::string(e.what()), "chemotaxis.xml with body genes sensor_angle 0.6, motor_offset 7: motor_offset: "
                                     "must be at most the body radius of chemotaxis.xml (5), got 7");
  }
  EXPECT_THROW(agent.set_parameters(std::vector<double>(25, 1.0)), Error) << "a genome without its genes";
}

}  // namespace
}  // namespace evodyn
