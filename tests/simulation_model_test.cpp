// The simulated model drops the display-only geoms (group 2) and nothing else: the same
// motion bit for bit, the task's geoms kept, includes still found, bad files still named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

int geoms_in_group(const mjModel* m, int group) {
  int n = 0;
  for (int g = 0; g < m->ngeom; ++g) n += m->geom_group[g] == group;
  return n;
}

TEST(SimulationModel, ChemotaxisLosesOnlyItsDisplayGeoms) {
  const ModelPtr full = load_model("chemotaxis.xml");
  const ModelPtr sim = load_simulation_model("chemotaxis.xml");
  ASSERT_GT(geoms_in_group(full.get(), kDisplayGeomGroup), 0);
  EXPECT_EQ(geoms_in_group(sim.get(), kDisplayGeomGroup), 0);
  EXPECT_EQ(sim->ngeom, full->ngeom - geoms_in_group(full.get(), kDisplayGeomGroup));
  EXPECT_GE(mj_name2id(sim.get(), mjOBJ_GEOM, "body"), 0);
  EXPECT_EQ(mj_name2id(sim.get(), mjOBJ_GEOM, "floor"), -1);
  EXPECT_EQ(sim->nbody, full->nbody);
  EXPECT_EQ(sim->nsite, full->nsite);
  EXPECT_EQ(sim->nu, full->nu);
  EXPECT_EQ(sim->body_mass[1], full->body_mass[1]);
}

TEST(SimulationModel, MovesExactlyAsTheFullModel) {
  const ModelPtr full = load_model("chemotaxis.xml");
  const ModelPtr sim = load_simulation_model("chemotaxis.xml");
  const DataPtr a = make_data(full.get()), b = make_data(sim.get());
  for (int s = 0; s < 500; ++s) {
    a->ctrl[0] = b->ctrl[0] = 0.5 + 0.5 * std::sin(0.05 * s);
    a->ctrl[1] = b->ctrl[1] = 0.5 + 0.5 * std::cos(0.03 * s);
    mj_step(full.get(), a.get());
    mj_step(sim.get(), b.get());
  }
  ASSERT_GT(std::abs(a->qpos[0]) + std::abs(a->qpos[1]), 10.0) << "the motors must move the body";
  for (int i = 0; i < full->nq; ++i) EXPECT_EQ(a->qpos[i], b->qpos[i]) << "qpos " << i;
}

class SimulationModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ / "parts");
  }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  testing::ScratchFolder scratch_;
  const std::filesystem::path& dir_ = scratch_.path();
};

TEST_F(SimulationModelFiles, IncludesResolveBesideTheFile) {
  write("parts/ball.xml", R"(<mujoco><worldbody><body name="ball"><joint type="free"/>)"
                          R"(<geom size="1"/></body></worldbody></mujoco>)");
  const auto path = write("parts/world.xml", R"(<mujoco><include file="ball.xml"/><worldbody>)"
                                             R"(<geom name="floor" group="2" type="plane" size="5 5 1"/>)"
                                             R"(</worldbody></mujoco>)");
  const ModelPtr sim = load_simulation_model(path.string());
  EXPECT_EQ(sim->ngeom, 1);
  EXPECT_GE(mj_name2id(sim.get(), mjOBJ_BODY, "ball"), 0);
}

TEST_F(SimulationModelFiles, AModelWithoutDisplayGeomsLoadsAsItIs) {
  const auto path = write("plain.xml", R"(<mujoco><worldbody><geom group="1" size="1"/>)"
                                       R"(<body><joint type="slide"/><geom size="1"/></body></worldbody></mujoco>)");
  EXPECT_EQ(load_simulation_model(path.string())->ngeom, 2);
}

TEST_F(SimulationModelFiles, ABrokenFileIsAnErrorNamingIt) {
  const auto path = write("broken.xml", "<mujoco><worldbody><geom size=\"1\"></worldbody>");
  try {
    load_simulation_model(path.string());
    FAIL() << "a malformed file must not load";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evodyn
