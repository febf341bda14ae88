// The lecture notes' ideas as the panels write them out with live numbers (issue 23): the
// step-through's product factor by factor, Euler's theorem, the rate matrix, and dV/dt term
// by term.
#include <gtest/gtest.h>

#include <string>

#include "bare_imgui.hpp"
#include "finite_numbers.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

// What the readouts say, as the sidebar draws them.
class NotesOnScreen : public test::BareImGui {
 protected:
  std::string textOf(const AppState& s) {
    return test::panelText(s, *registry().of(s.lab).view(s));
  }
};

#define EXPECT_SAYS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(NotesOnScreen, TheProductGrowsFactorByFactorAndTheLockIsNamed) {
  AppState s = labs::stateFromJson(presetJson("gimbal-steps-lock"), AppState{});
  const std::string two = textOf(s);
  EXPECT_SAYS(two, "turn by turn: 2 of 3 turns made");
  EXPECT_SAYS(two, "R = Rz(α)·Ry(β) = Rz(40.0°)·Ry(90.0°)");
  EXPECT_SAYS(two, "q = qz(α) ⊗ qy(β)");
  EXPECT_SAYS(two, "P1 ⊗ q2 = Q(q2)·P1");
  EXPECT_SAYS(two, "turn 3's axis lies on turn 1's: turns 1 and 3 act as one");  // only α−γ counts
  s.section<GimbalState>().turns = 1.5;
  const std::string half = textOf(s);
  EXPECT_SAYS(half, "turn by turn: 1 of 3 made, turn 2 at 50 %");
  EXPECT_SAYS(half, "Rz(40.0°)·Ry(45.0°)");
  EXPECT_EQ(half.find("act as one"), std::string::npos) << "not before turn 3";
  // Extrinsic: the later turn on the left.
  const std::string fixed =
      textOf(labs::stateFromJson(presetJson("gimbal-steps-extrinsic"), AppState{}));
  EXPECT_SAYS(fixed, "R = Ry(β)·Rx(α) = Ry(60.0°)·Rx(30.0°)");
  EXPECT_SAYS(fixed, "q2 ⊗ P1 = Q(P1)·q2");
}

TEST_F(NotesOnScreen, EulersTheoremIsWrittenOutWithItsNumbers) {
  const std::string text = textOf(labs::stateFromJson(presetJson("gimbal-euler-axis"), AppState{}));
  // ZYX (20°, 20°, 70°): one turn of 71.466° about (0.9102, 0.4078, 0.0719) (convert).
  EXPECT_SAYS(text, "Euler's theorem: R is one turn of φ = 71.5° about a");
  EXPECT_SAYS(text, "R·a = ( 0.9102,  0.4078,  0.0719) = a");
  EXPECT_SAYS(text, "trace R = 1.6357 = 1 + 2 cos φ = 1.6357");
}

TEST_F(NotesOnScreen, TheRatesLabShowsItsRateMatrix) {
  // rates-near-lock at t = 2 s: Z-Y-X at β = 60°, γ = 180°.
  const std::string text = textOf(labs::stateFromJson(presetJson("rates-near-lock"), AppState{}));
  EXPECT_SAYS(text, "det E = -0.5000 = −cos β");
  EXPECT_SAYS(text, "E⁻¹ =");
  EXPECT_SAYS(text, "-2.00");
}

TEST_F(NotesOnScreen, TheLyapunovDerivativeCancelsInTheNumbers) {
  // control-unwinding at t = 13 s: dV/dt = −0.188, the stiffness terms ±0.23.
  const std::string text = textOf(labs::stateFromJson(presetJson("control-unwinding"), AppState{}));
  EXPECT_SAYS(text, "s = +1,");  // the η_e the plain law steers to
  EXPECT_SAYS(text, "ωᵀu = −ωᵀK_dω − k·s·ωᵀε_e = -0.188 + 0.23");
  EXPECT_SAYS(text, "= k·s·ωᵀε_e = -0.23");
  EXPECT_SAYS(text, "dV/dt = −ωᵀK_dω = -0.188");
  EXPECT_SAYS(text, "LaSalle");
}

TEST_F(NotesOnScreen, ActiveAndPassiveSideBySide) {
  AppState s;
  s.lab = "gimbal";
  GimbalState& g = s.section<GimbalState>();
  g.alphaDeg = 40;
  g.betaDeg = 60;
  g.gammaDeg = 30;
  EXPECT_EQ(textOf(s).find("4ηε from C"), std::string::npos) << "only with the passive form";
  g.passive = true;
  const std::string text = textOf(s);
  // ε = (0.0454, 0.5305, 0.1645, 0.8303): r23 = 2(ε2ε3 − ηε1) = 0.099, c23 = 2(ε2ε3 + ηε1)
  // = 0.250; 4ηε = (0.151, 1.762, 0.546) read either way.
  EXPECT_SAYS(text, "r23 = 2(ε2ε3 − ηε1)");
  EXPECT_SAYS(text, "0.099, c23 = 2(ε2ε3 + ηε1) = 0.250");
  const std::string both = "(0.151, 1.762, 0.546)";
  const std::size_t first = text.find(both);
  ASSERT_NE(first, std::string::npos) << text;
  EXPECT_NE(text.find(both, first + 1), std::string::npos) << "from R and from C alike";
  EXPECT_SAYS(text, "4ηε from C: (c23 − c32, c31 − c13, c12 − c21)");
  EXPECT_EQ(text.find("a half turn"), std::string::npos);
  // A half turn about z: η = 0, eq. 6's |εi| and the ε3 branch.
  g.alphaDeg = 180;
  g.betaDeg = 0;
  g.gammaDeg = 0;
  const std::string half = textOf(s);
  EXPECT_SAYS(half, "a half turn: η = 0");
  EXPECT_SAYS(half, "(0.000, 0.000, 1.000)");
  EXPECT_SAYS(half, "takes branch ε3");
}

}  // namespace
}  // namespace gimbal::labs
