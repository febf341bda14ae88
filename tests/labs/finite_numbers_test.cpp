// Issue 20: every number a lab shows is finite, for any state its validator accepts. Random
// states are the lab's defaults with a third of the numbers in its section changed at random
// (across scales, signs, zero and the tiny); whatever the state file accepts is then drawn:
// the scene's every vertex, matrix and label, and the panels' every line of text (captured
// with ImGui's logging on a bare context).
#include "finite_numbers.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "bare_imgui.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"

namespace gimbal::labs {
namespace {

using Json = nlohmann::json;

// A number like `v` or far from it: the same, a factor of 10⁻³..10³ away, the other sign,
// zero, 10⁻²⁰⁰, or a whole number of turns.
double perturbed(double v, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
    case 0:
      return v;
    case 1:
      return v * std::pow(10.0, 6 * unit(rng) - 3);
    case 2:
      return -v;
    case 3:
      return 0.0;
    case 4:
      return 1e-200;
    case 5:
      return 360.0 * std::uniform_int_distribution<int>(-3, 3)(rng);
    case 6:
      return (2 * unit(rng) - 1) * std::pow(10.0, 7 * unit(rng));
    default:
      return v + 2 * unit(rng) - 1;
  }
}

void perturb(Json& j, std::mt19937_64& rng) {
  if (j.is_number()) {
    if (rng() % 3 == 0) j = perturbed(j.get<double>(), rng);  // a third: most states load
  } else if (j.is_boolean()) {
    if (rng() % 2) j = !j.get<bool>();
  } else if (j.is_object() || j.is_array()) {
    for (Json& child : j) perturb(child, rng);
  }
}

class EveryLabsNumbers : public test::BareImGui {};

TEST_F(EveryLabsNumbers, AreFiniteForEveryStateTheStateFileAccepts) {
  std::mt19937_64 rng(20);
  constexpr int kTries = 60;
  for (const auto& lab : registry().all()) {
    AppState defaults;
    defaults.lab = lab->name();
    const Json section = Json::parse(lab->writeSection(defaults).dump());
    int accepted = 0;
    for (int i = 0; i < kTries; ++i) {
      Json changed = section;
      perturb(changed, rng);
      const std::string text = Json{{"scene", lab->name()}, {lab->name(), changed}}.dump();
      AppState s;
      try {
        s = stateFromJson(text, AppState{});
      } catch (const StateError&) {
        continue;  // refused with a message: nothing is drawn
      }
      ++accepted;
      const std::unique_ptr<LabView> view = lab->view(s);
      const std::string problem = test::sceneProblem(view->scene(lab->cameraFor(s, 16.0f / 9)));
      EXPECT_EQ(problem, "") << text;
      const std::string panels = test::panelText(s, *view);
      EXPECT_FALSE(test::showsANonFiniteNumber(panels)) << text << "\n" << panels;
      EXPECT_GT(panels.size(), 100u) << "nothing was logged";
    }
    // Enough accepted states that the test says something about the lab.
    EXPECT_GE(accepted, kTries / 10) << lab->name();
  }
}

TEST(ShowsANonFiniteNumber, FindsNanAndInfAsWordsOnly) {
  using test::showsANonFiniteNumber;
  EXPECT_TRUE(showsANonFiniteNumber("V = nan"));
  EXPECT_TRUE(showsANonFiniteNumber("-inf°"));
  EXPECT_TRUE(showsANonFiniteNumber("(-NaN, 0)"));
  EXPECT_FALSE(showsANonFiniteNumber("the info panel, financial"));
}

}  // namespace
}  // namespace gimbal::labs
