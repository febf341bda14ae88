// The scene in words, for a screen reader: each lab's summary says its state from its own
// readouts, for every preset, and leaves out a clause whose readout a lesson conceals.
#include "labs/spoken.hpp"

#include <gtest/gtest.h>

#include "labs/gunner/gunner_lab.hpp"
#include "labs/gunner/gunner_panel.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

TEST(SpokenSummary, EveryLabSaysEveryPresetFromItsReadouts) {
  for (const std::string& preset : presetNames()) {
    const AppState state = stateFromJson(presetJson(preset), AppState{});
    const Lab& lab = registry().of(state.lab);
    const std::string said = spokenSummary(lab, state);
    EXPECT_EQ(said.rfind(std::string(lab.title()) + ": ", 0), 0u) << preset << ": " << said;
    EXPECT_EQ(said.find('{'), std::string::npos) << preset << ": " << said;
  }
}

TEST(SpokenSummary, TheGunnerAtTheZenithSaysTheLostDegreeOfFreedom) {
  gunner::GunnerLab lab;
  AppState s;
  s.lab = "gunner";
  s.section<GunnerState>().elevationDeg = 25.0;
  s.section<GunnerState>().azimuthDeg = 135.0;
  EXPECT_EQ(spokenSummary(lab, s),
            "Gunner's mount: elevation 25.0°, azimuth 135.0°; 2 effective degrees of freedom; a "
            "sideways aim needs the ring to turn 1.1 times as fast");
  s.section<GunnerState>().elevationDeg = 90.0;
  const std::string zenith = spokenSummary(lab, s);
  EXPECT_NE(zenith.find("1 effective degrees of freedom"), std::string::npos) << zenith;
  EXPECT_NE(zenith.find("turn ∞ times"), std::string::npos) << zenith;
  // A lesson asking how many DOF are left: neither clause that answers it is said.
  lab.conceal(gunner::kDofReadout | gunner::kRateFactor);
  EXPECT_EQ(spokenSummary(lab, s), "Gunner's mount: elevation 90.0°, azimuth 135.0°");
}

}  // namespace
}  // namespace gimbal::labs
