#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "contact/contact_history.hpp"
#include "contact/sub_models.hpp"
#include "io/contact_table.hpp"
#include "sim/time_step.hpp"
#include "state/particle_state.hpp"

namespace regolith::testing {
namespace {

// The catalogue of the contact law's sub-models (contact/sub_models.hpp) against what the rest
// of the code and the manual say: every key the contact table reads and writes is owned by one
// sub-model or by the law, a law turns on one sub-model of each family (cohesion: any), and
// docs/dem.md names every key.

contact::ContactParameters everything_on() {
  contact::ContactParameters p;
  p.surface_energy = 0.01;
  p.adhesion = contact::Adhesion::jkr;
  p.jkr_rupture = contact::JkrRupture::pull_off;  // not the default: the table writes it
  p.tangential_stiffness = 10.0;
  p.rolling_stiffness = 1e-4;
  return p;
}

std::set<std::string> owned_keys() {
  std::set<std::string> keys;
  for (const auto& m : contact::sub_models()) keys.insert(m.parameters.begin(), m.parameters.end());
  for (const char* key : contact::law_parameters()) keys.insert(key);
  return keys;
}

TEST(SubModels, TheContactTableWritesExactlyTheKeysTheSubModelsOwn) {
  std::set<std::string> written;
  for (const auto& [key, value] : io::contact_table(everything_on())) {
    written.insert(std::string(key.str()));
  }
  contact::ContactParameters paper;
  paper.tensile_strength = 20.0;
  for (const auto& [key, value] : io::contact_table(paper)) written.insert(std::string(key.str()));
  EXPECT_EQ(written, owned_keys());
}

TEST(SubModels, ALawTurnsOnOneOfEachFamilyAndItsCohesions) {
  auto families = [](const contact::ContactParameters& p) {
    std::map<contact::Family, std::vector<std::string>> on;
    for (const auto* m : contact::active_sub_models(p)) on[m->family].push_back(m->name);
    return on;
  };
  auto on = families(contact::ContactParameters{});
  EXPECT_EQ(on[contact::Family::normal], std::vector<std::string>{"hertz"});
  EXPECT_EQ(on[contact::Family::damping], std::vector<std::string>{"linear_dashpot"});
  EXPECT_TRUE(on[contact::Family::cohesion].empty());
  EXPECT_EQ(on[contact::Family::tangential], std::vector<std::string>{"spring_coulomb"});
  EXPECT_EQ(on[contact::Family::rolling], std::vector<std::string>{"rolling_spring"});

  on = families(everything_on());
  EXPECT_EQ(on[contact::Family::cohesion], std::vector<std::string>{"jkr"});
  contact::ContactParameters both;
  both.tensile_strength = 20.0;
  both.surface_energy = 0.01;  // DMT's pull adds to the paper's
  both.damping = contact::NormalDamping::constant_restitution;
  on = families(both);
  EXPECT_EQ(on[contact::Family::cohesion], (std::vector<std::string>{"tensile_pull", "dmt"}));
  EXPECT_EQ(on[contact::Family::damping], std::vector<std::string>{"constant_restitution"});
  for (const auto& m : contact::sub_models()) {
    EXPECT_GT(std::string(m.citation).size(), 10u) << m.name;
    EXPECT_FALSE(m.ledger.empty()) << m.name;
  }
}

// The history parts of a law's sub-models are its contact's history: the eight doubles of
// ContactHistory for every law (the springs odd under exchange, the powers even, as the
// neighbour list flips them), and JKR's contact radius beside them.
TEST(SubModels, TheirHistoryPartsAreTheContactsHistory) {
  auto doubles = [](const contact::ContactParameters& p, bool odd) {
    int n = 0;
    for (const auto* m : contact::active_sub_models(p)) {
      if (m->name == std::string("jkr")) continue;  // its own slice
      for (const auto& part : m->history) n += part.odd_under_exchange == odd ? part.doubles : 0;
    }
    return n;
  };
  for (const auto& p : {contact::ContactParameters{}, everything_on()}) {
    EXPECT_EQ(doubles(p, true) + doubles(p, false),
              static_cast<int>(sizeof(contact::ContactHistory) / sizeof(double)));
    EXPECT_EQ(doubles(p, true), 6);  // tangential and rolling: the two Vec3 of ContactHistory
  }
  const auto* jkr = contact::active_sub_models(everything_on())[1];
  ASSERT_EQ(jkr->name, std::string("jkr"));
  ASSERT_EQ(jkr->history.size(), 1u);
  EXPECT_EQ(jkr->history[0].doubles, 1);
  EXPECT_FALSE(jkr->history[0].odd_under_exchange);
}

// The step is the shortest of the active sub-models' limits and the wall's: a stiff
// tangential spring takes it over from Hertz, and its reason says so.
TEST(SubModels, TheShortestActiveLimitSetsTheStep) {
  state::ParticleState g;
  g.add_grain(0, {0, 0, 0}, {}, {}, 0.01, 3200.0, false);
  contact::ContactParameters p;
  const contact::WallParameters wall;
  const auto hertz = sim::choose_time_step(g, p, wall, 0.1, 50.0);
  EXPECT_NE(hertz.reason.find("Hertz contact time"), std::string::npos) << hertz.reason;
  p.tangential_stiffness = 1e9;
  const auto spring = sim::choose_time_step(g, p, wall, 0.1, 50.0);
  EXPECT_NE(spring.reason.find("tangential spring"), std::string::npos) << spring.reason;
  // 2 pi sqrt((2/7) m* / k_t) / 50, m* half the grain's mass.
  EXPECT_DOUBLE_EQ(spring.time_step,
                   2.0 * 3.141592653589793 * std::sqrt(2.0 / 7.0 * 0.5 * g.mass[0] / 1e9) / 50.0);
  EXPECT_LT(spring.time_step, hertz.time_step);
}

TEST(SubModels, TheManualNamesEveryKey) {
  std::ifstream in(std::string(REGOLITH_SOURCE_DIR) + "/docs/dem.md");
  ASSERT_TRUE(in) << "docs/dem.md";
  std::stringstream text;
  text << in.rdbuf();
  for (const std::string& key : owned_keys()) {
    EXPECT_NE(text.str().find("`" + key + "`"), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace regolith::testing
