// The lessons: each step's set-up, what it hides until it is revealed, and the key numbers
// of its revealed answer, read as the panel shows them (ui::Transcript) and checked against
// the core and docs/math.md; and how the lessons open, move and end.
#include "labs/lessons.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "bare_imgui.hpp"
#include "core/matrix.hpp"
#include "core/mount.hpp"
#include "core/quaternion.hpp"
#include "labs/control/control_lab.hpp"
#include "labs/control/control_panel.hpp"
#include "labs/control/control_state.hpp"
#include "labs/gimbal/gimbal_panel.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/gunner/gunner_lab.hpp"
#include "labs/gunner/gunner_panel.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/interpolate/interpolate_panel.hpp"
#include "labs/platform/platform_lab.hpp"
#include "labs/platform/platform_state.hpp"
#include "labs/rates/rates_lab.hpp"
#include "labs/rates/rates_panel.hpp"
#include "labs/rates/rates_state.hpp"
#include "labs/spoken.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

std::string format(const char* f, double v) {
  char text[64];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

class LessonSteps : public test::BareImGui {
 protected:
  // Sets up the step with this title, as choosing it in the panel does.
  void go(const std::string& title) {
    for (int i = 0; i < lessons.stepCount(); ++i) {
      lessons.go(i, s);
      if (lessons.current().title == title) {
        ASSERT_NO_THROW(labs::validateState(s)) << title;
        ASSERT_STREQ(labs.of(s.lab).name(), lessons.stepLab().name()) << title;
        return;
      }
    }
    FAIL() << "no step " << title;
  }
  // What the lab's views hide now.
  Readouts hidden() const { return labs.of(s.lab).concealed(); }

  // The lessons panel's paragraphs as it draws them: the question, and the answer once
  // revealed.
  std::string lessonPanel() {
    ui::Transcript transcript;
    ImGui::NewFrame();
    ImGui::Begin("lesson");
    bool open = true;
    lessons.draw(s, {}, open);
    ImGui::End();
    ImGui::Render();
    return transcript.text();
  }

  // Reveals the answer and returns the panel's text, the answer's paragraphs last.
  std::string answer() {
    lessons.reveal();
    EXPECT_EQ(hidden(), 0u);
    const std::string text = lessonPanel();
    // Never a negative zero.
    EXPECT_EQ(text.find("-0.000"), std::string::npos) << text;
    return text;
  }

  // What the frame shows now: the lab's readout as ImGui logs its text, and the scene's
  // labels.
  std::string shown() {
    const std::unique_ptr<LabView> view = labs.of(s.lab).view(s);
    ImGui::NewFrame();
    ImGui::SetNextWindowSize(ImVec2(900, 2000));  // no row wraps: each logged whole
    ImGui::Begin("readout");
    ImGui::LogToClipboard();
    view->drawReadout({});
    ImGui::LogFinish();
    ImGui::End();
    ImGui::Render();
    std::string text = ImGui::GetClipboardText();
    const Lab& lab = labs.of(s.lab);
    for (const scene::Label& label : view->scene(lab.cameraFor(s, 16.0f / 9)).labels) {
      text += "\n[label] " + label.text;
    }
    text += "\n[spoken] " + spokenSummary(lab, s);  // what the page's live region says
    return text;
  }

  Labs labs;
  Lessons lessons{labs};
  AppState s;
};

#define EXPECT_SAYS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// Whether `text` is specific enough to give a value away when found in a frame's text: not
// "1" or "0.000", which any frame holds.
bool telling(const std::string& text) {
  return text.size() >= 4 && text.find_first_not_of("-+0.1") != std::string::npos;
}

// The texts a concealed readout's value would be recognised by: as the step's answer
// prints it, and with 1 to 4 decimals; each number of a vector or matrix on its own.
std::set<std::string> valueTexts(const LessonStepSource& step, const std::string& name,
                                 const ReadoutValue& value) {
  std::vector<ReadoutFormat> formats;
  for (const AnswerParagraph& p : step.answer) {
    for (const Placeholder& placeholder : p.prose.prose.placeholders) {
      if (placeholder.ref.readout == name && placeholder.ref.state.empty()) {
        formats.push_back(placeholder.format);
      }
    }
  }
  for (const char* f : {".1f", ".2f", ".3f", ".4f"}) formats.push_back(*parseReadoutFormat(f));
  std::vector<ReadoutValue> numbers;
  if (const auto* m = std::get_if<Eigen::MatrixXd>(&value)) {
    for (Eigen::Index i = 0; i < m->size(); ++i) numbers.emplace_back((*m)(i));
  } else {
    numbers.push_back(value);
  }
  std::set<std::string> texts;
  for (const ReadoutValue& v : numbers) {
    if (const auto* words = std::get_if<std::string>(&v)) {
      if (words->size() >= 4) texts.insert(*words);
      continue;
    }
    for (const ReadoutFormat& f : formats) {
      const std::string text = formatReadout(v, f);
      if (telling(text)) texts.insert(text);
    }
  }
  return texts;
}

// Issue 21: in every shipped step, before the answer is revealed nothing the frame shows
// (the readout panel with its plots' captions, the scene's labels, the lessons panel) holds
// a concealed readout's value in any format; once revealed, the answer prints them.
TEST_F(LessonSteps, NoStepShowsAConcealedReadoutBeforeTheReveal) {
  int concealing = 0;
  for (int i = 0; i < lessons.stepCount(); ++i) {
    lessons.go(i, s);
    const LessonStepSource& step = lessons.current();
    SCOPED_TRACE(step.title);
    if (step.conceal.empty()) continue;
    ++concealing;
    EXPECT_NE(hidden(), 0u);
    const std::string before = shown() + "\n" + lessonPanel();
    const std::vector<Readout> readouts = lessons.stepLab().readouts();
    // A concealed value that equals a shown one cannot be hidden, nor does it answer
    // anything: the worked example's ε1 = 0.5 and ε4 = 0.866 are also entries of its R.
    std::set<std::string> shownTexts;
    for (const Readout& r : readouts) {
      if (std::find(step.conceal.begin(), step.conceal.end(), r.name) != step.conceal.end()) {
        continue;
      }
      const std::set<std::string> texts = valueTexts(step, r.name, r.value(s));
      shownTexts.insert(texts.begin(), texts.end());
    }
    for (const std::string& name : step.conceal) {
      const Readout* r = findReadout(readouts, name);
      ASSERT_NE(r, nullptr) << name;
      for (const std::string& text : valueTexts(step, name, r->value(s))) {
        if (shownTexts.count(text)) continue;
        EXPECT_EQ(before.find(text), std::string::npos)
            << name << " = " << text << " shows before the reveal:\n"
            << before;
      }
    }
    const std::vector<AnswerText> expected = renderAnswer(step, lessons.stepLab(), s, labs);
    const std::string after = answer();
    for (const AnswerText& p : expected) EXPECT_SAYS(after, p.text);
  }
  EXPECT_GE(concealing, 10);
}

// Issue 21: before the answer is revealed, nothing the frame shows answers the question
// (the panel, its plots' captions and the scene's labels); after it, the same readouts are
// back.
TEST_F(LessonSteps, NothingShownBeforeTheRevealAnswersTheQuestion) {
  const struct {
    const char* step;
    std::vector<std::string> answers;  // what would give the answer away
  } cases[] = {
      {"Which one went wrong?", {"off by"}},
      {"350° about z", {"still to go", "° to go"}},
      {"25° or 80°?", {"σ2", "× ", "%", "cos e)"}},
      {"Straight up", {"unbounded", "σ2", "× 0.000", "%"}},
      {"The long way round", {"shortest turn"}},
      {"Turn 3 at the lock", {"lies on turn 1", "act as one", "on turn 1's axis"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.step);
    go(c.step);
    const std::string before = shown();
    for (const std::string& part : c.answers) {
      EXPECT_EQ(before.find(part), std::string::npos) << part << " in:\n" << before;
    }
    lessons.reveal();
    const std::string after = shown();
    EXPECT_NE(after.find(c.answers.front()), std::string::npos) << after;
  }
}

// --- the gunner's mount ------------------------------------------------------------------

TEST_F(LessonSteps, TwentyFiveOrEightyTheTargetSlidesAcrossTheSightAtTenDegreesPerSecond) {
  go("25° or 80°?");
  EXPECT_EQ(s.section<GunnerState>().elevationDeg, 25.0);
  EXPECT_EQ(hidden(), gunner::kRateFactor);
  // On the line of sight at first, then off it by the slide's 10°/s.
  const Eigen::Vector3d gun =
      GunnerMount{deg2rad(s.section<GunnerState>().azimuthDeg), deg2rad(25.0)}.lineOfSight();
  const auto targetSight = [&] {
    return GunnerMount{deg2rad(s.section<GunnerState>().target.azimuthDeg),
                       deg2rad(s.section<GunnerState>().target.elevationDeg)}
        .lineOfSight();
  };
  EXPECT_LT((targetSight() - gun).norm(), 1e-12);
  Lab& lab = labs.of("gunner");
  EXPECT_TRUE(lab.running());
  lab.step(s, 0.3, {});
  EXPECT_NEAR(rad2deg(std::acos(std::min(1.0, targetSight().dot(gun)))), 3.0, 1e-6);

  const std::string text = answer();
  // docs/math.md §2: the ring turns at 1/cos e times the sideways rate.
  for (double e : {25.0, 80.0}) {
    const double factor = GunnerMount{0.0, deg2rad(e)}.azimuthRateFactor();
    EXPECT_NEAR(factor, 1.0 / std::cos(deg2rad(e)), 1e-12);
    EXPECT_SAYS(text, format("%.1f°/s", 10.0 * factor) + format(" (×%.2f)", factor));
  }
  EXPECT_SAYS(text, "×1.10");
  EXPECT_SAYS(text, "×5.76");
}

TEST_F(LessonSteps, StraightUpHidesTheDofUntilRevealedAndAnswersOne) {
  go("Straight up");
  EXPECT_EQ(s.section<GunnerState>().elevationDeg, 90.0);
  EXPECT_EQ(hidden(), gunner::kDofReadout | gunner::kRateFactor);
  const std::string text = answer();
  const GunnerMount m{deg2rad(s.section<GunnerState>().azimuthDeg), deg2rad(90.0)};
  EXPECT_EQ(m.effectiveDof(), 1);
  EXPECT_SAYS(text, "Effective DOF = 1");
  EXPECT_SAYS(text, "1.000 and 0.000");
}

TEST_F(LessonSteps, TryToAimWaitsForSpaceAndAnswersWhereTheRateAndThePerfectGunnerFail) {
  go("Try to aim");
  gunner::GunnerLab& lab = dynamic_cast<gunner::GunnerLab&>(labs.of("gunner"));
  EXPECT_TRUE(lab.exercise.ready());
  EXPECT_FALSE(lab.exercise.running());
  EXPECT_STREQ(lab.playNoun(s), "pass");
  const double t0 = lab.exercise.time();
  lab.step(s, 1.0, {});
  EXPECT_EQ(lab.exercise.time(), t0);  // it does not start by itself
  // The gun starts on the target, 15° up.
  EXPECT_NEAR(s.section<GunnerState>().elevationDeg, 15.0, 1e-9);
  EXPECT_LT(lab.exercise.errorDeg(), 1e-9);

  const std::string text = answer();
  // The default pass: y = cot 85°, v = 2√(cot²15° − y²)/16; the rate v·y·tan²e reaches
  // 60°/s where tan²e = limit/(v·y).
  const double y = 1.0 / std::tan(deg2rad(85.0));
  const double v = 2.0 * std::sqrt(std::pow(1.0 / std::tan(deg2rad(15.0)), 2) - y * y) / 16.0;
  const double over = rad2deg(std::atan(std::sqrt(deg2rad(60.0) / (v * y))));
  EXPECT_SAYS(text, "v·y·tan²e");
  EXPECT_SAYS(text, format("at e = %.1f°", over));
  EXPECT_SAYS(text, format("v/y = %.0f°/s", rad2deg(v / y)));
  // Where the perfect, rate-limited gunner loses it (checked by an independent lag
  // integral in aim_exercise_test): the 84.7°.
  EXPECT_SAYS(text, "only at e = 84.7°");

  lab.setPlaying(s, true);  // Space
  EXPECT_TRUE(lab.exercise.running());
  lab.step(s, 0.5, {});
  EXPECT_EQ(lab.exercise.time(), 0.5);
}

// --- the Euler gimbal -----------------------------------------------------------------------

TEST_F(LessonSteps, BetaPlusNinetyTogetherLeavesTheBodyStillAndOnlyAlphaMinusGammaIsDetermined) {
  go("β = 90°");
  EXPECT_EQ(hidden(), gimbal_lab::kDetermined);
  const EulerSequence zyx = *EulerSequence::parse("ZYX");
  const Eigen::Matrix3d R = eulerToMatrix(zyx, {deg2rad(40), deg2rad(90), deg2rad(15)});
  const EulerSolution solved = matrixToEuler(zyx, R);
  ASSERT_EQ(solved.combination, LockCombination::AlphaMinusGamma);
  const std::string text = answer();
  // docs/math.md §1: α = 40°, γ = 15° at +90°: α−γ = 25°.
  EXPECT_SAYS(text, "Only α−γ is determined: 25.0°");
  const double opposite =
      (eulerToMatrix(zyx, {deg2rad(70), deg2rad(90), deg2rad(-15)}) - R).cwiseAbs().maxCoeff();
  EXPECT_SAYS(text, "together changes R by at most 0.0000");
  EXPECT_SAYS(text, format("changes it by at most %.4f", opposite));
  EXPECT_SAYS(text, "\"together\" leaves the body still");
}

TEST_F(LessonSteps, BetaMinusNinetyOppositeLeavesTheBodyStillAndOnlyAlphaPlusGammaIsDetermined) {
  go("β = −90°");
  EXPECT_EQ(hidden(), gimbal_lab::kDetermined);
  const std::string text = answer();
  // docs/math.md §1: α + γ = 55° at −90°.
  EXPECT_SAYS(text, "Only α+γ is determined: 55.0°");
  EXPECT_SAYS(text, "opposite ways (+30°, −30°) changes it by at most 0.0000");
  EXPECT_SAYS(text, "\"opposite\" leaves the body still");
}

TEST_F(LessonSteps, TheSingularMatrixNamesTheEntriesTheLockFixes) {
  go("The singular matrix");
  EXPECT_EQ(hidden(), gimbal_lab::kLockLegend | gimbal_lab::kDetermined);
  const std::string text = answer();
  // docs/math.md §1, β = +90°: the first column (0, 0, −1) and the last row (−1, 0, 0).
  EXPECT_SAYS(text, "r11, r21, r31, r32, r33 hold only 0 and ±1");
  EXPECT_SAYS(text, "r12, r13, r22, r23 are ±cos and ±sin of one angle, α−γ");
  EXPECT_SAYS(text, "det[a1 a2 a3] = 0.0000");

  // Away from lock the text does not claim it.
  s.section<GimbalState>().betaDeg = 80.0;
  const std::string away = answer();
  EXPECT_EQ(away.find("only 0 and ±1"), std::string::npos) << away;
}

TEST_F(LessonSteps, TheWorkedExampleUsesTheNearestRotationAsConvertDoes) {
  go("The worked example");
  EXPECT_EQ(hidden(), gimbal_lab::kEulerParams);
  const std::string text = answer();
  Eigen::Matrix3d slide;
  slide << 1, 0, 0, 0, 0.5, -0.87, 0, 0.87, 0.5;
  // docs/math.md §3: max|RᵀR − 1| = 0.0069; the nearest rotation gives
  // ε = (0.5008573, 0, 0, 0.8655299), candidates 1.0034322 and 2.9965678.
  EXPECT_NEAR(orthonormalityError(slide), 0.0069, 5e-5);
  EXPECT_SAYS(text, "off orthonormal by 0.0069");
  const RobustExtraction nearest = fromActiveRobust(nearestRotation(slide));
  EXPECT_NEAR(nearest.params.eps.x(), 0.5008573, 1e-7);
  EXPECT_SAYS(text, "ε = (0.5009, 0.0000, 0.0000, 0.8655)");
  EXPECT_SAYS(text, "4εi² = (1.0034, 0.0000, 0.0000, 2.9966)");
  EXPECT_SAYS(text, "the largest is 4ε4²");
  // The exact 60° turn: (0.5, 0, 0, 0.8660254).
  EXPECT_SAYS(text, "ε = (0.5000, 0.0000, 0.0000, 0.8660)");
}

TEST_F(LessonSteps, HalfATurnIsStagedAboutBodyXWithoutALockAndTheTraceFormulaDividesByZero) {
  go("Half a turn");
  EXPECT_EQ(hidden(), gimbal_lab::kEulerParams);
  const GimbalModel m = gimbal_lab::modelOf(s.section<GimbalState>());
  EXPECT_FALSE(m.locked());  // no gimbal-lock banner over the quaternion lesson
  const EulerParams::AxisAngle turn = fromActive(m.R).toAxisAngle();
  EXPECT_NEAR(rad2deg(turn.angle), 180.0, 1e-9);
  EXPECT_LT((turn.axis.cwiseAbs() - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  // The core's trace formula is not finite there (docs/math.md §3).
  EXPECT_FALSE(fromActiveTrace(m.R).toVector().allFinite());
  const std::string text = answer();
  EXPECT_SAYS(text, "division by zero");
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  EXPECT_EQ(text.find("inf"), std::string::npos) << text;
  EXPECT_SAYS(text, "ε = (1.0000, 0.0000, 0.0000, 0.0000)");
  EXPECT_SAYS(text, "the largest is 4ε1²");
}

// The traps between tools: every number from Eigen itself here, not from core/conventions.
TEST_F(LessonSteps, TheTrapsBetweenToolsHideTheOtherToolsAndAnswerWithEigensOwnNumbers) {
  go("The traps between tools");
  EXPECT_EQ(hidden(),
            gimbal_lab::kConventions | gimbal_lab::kDetermined | gimbal_lab::kEulerParams);
  const EulerSequence zyx = *EulerSequence::parse("ZYX");
  const Eigen::Vector3d a(deg2rad(40), deg2rad(90), deg2rad(15));
  const Eigen::Matrix3d R = eulerToMatrix(zyx, a);
  const auto degreesBetween = [](const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
    return rad2deg(Eigen::AngleAxisd(A.transpose() * B).angle());
  };
  const auto triple = [](const Eigen::Vector3d& radians) {
    const Eigen::Vector3d d = rad2deg(1.0) * radians;
    char text[96];
    std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f)°", d[0], d[1], d[2]);
    return std::string(text);
  };
  const std::string text = answer();
  EXPECT_SAYS(text, "only α−γ = 25.0° is determined");
  EXPECT_SAYS(text, "'ZYX' (40, 90, 15) is this R, and so is 'xyz' (15, 90, 40)");
  const Eigen::Matrix3d lower = eulerToMatrix(*EulerSequence::parse("zyx"), a);
  EXPECT_SAYS(text, format("is another rotation, %.1f° away", degreesBetween(R, lower)));
  EXPECT_SAYS(text, "R.eulerAngles(2, 1, 0) returns " + triple(R.eulerAngles(2, 1, 0)));
  // The negative first angle the answer takes: −|α| − 10°, β/3 + 20°, γ.
  const Eigen::Vector3d negative(deg2rad(-50), deg2rad(50), deg2rad(15));
  const Eigen::Vector3d eigens = eulerToMatrix(zyx, negative).eulerAngles(2, 1, 0);
  EXPECT_GE(eigens[0], 0.0);
  EXPECT_SAYS(text, triple(negative) + " comes back as " + triple(eigens));
  // Hamilton numbers read as JPL give Rᵀ; scalar first read as scalar last another turn.
  EXPECT_SAYS(text, format("give Rᵀ, %.1f° away", degreesBetween(R, R.transpose())));
  const Eigen::Quaterniond q(R);  // w ≥ 0 here, as the panel prints it
  ASSERT_GE(q.w(), 0.0);
  const Eigen::Quaterniond shifted(q.z(), q.w(), q.x(),
                                   q.y());  // (w, x, y, z) read as (x, y, z, w)
  EXPECT_SAYS(text,
              format("it is a rotation %.1f° away", degreesBetween(R, shifted.toRotationMatrix())));
}

// --- rate kinematics and attitude control --------------------------------------------------

TEST_F(LessonSteps, RatesNearLockHidesTheFactorAndAnswersFromTheRun) {
  go("Rates near lock");
  EXPECT_EQ(hidden(), rates::kLockFactor);
  const std::string text = answer();
  const double omega = s.section<RatesState>().omegaDegPerS.norm();
  EXPECT_SAYS(text, format("|ω| = %.2f °/s", omega));
  // docs/math.md §4's table: α̇ = r sin γ / cos β for r = 1 rad/s, γ = 45°.
  std::string table = "(";
  for (double beta : {0.0, 89.0, 89.9, 89.99}) {
    table += format(table.size() > 1 ? ", %.4g" : "%.4g",
                    std::sin(deg2rad(45)) / std::cos(deg2rad(beta)));
  }
  EXPECT_SAYS(text, table + ") rad/s at β = 0°, 89°, 89.9° and 89.99°");
}

TEST_F(LessonSteps, WhichOneWentWrongHidesTheErrorsAndNamesTheEulerIntegration) {
  go("Which one went wrong?");
  EXPECT_EQ(hidden(), rates::kErrors);
  const std::string text = answer();
  const std::unique_ptr<LabView> live = labs.of(s.lab).view(s);
  const auto& view = dynamic_cast<const rates::RatesView&>(*live);
  EXPECT_SAYS(text, format("is off by %.2f° now", view.sample().errEulerDeg));
  EXPECT_GT(view.sample().errEulerDeg, 1.0);  // the preset: about 5°
}

TEST_F(LessonSteps, ThreeFiftyAboutZHidesTheWholeTurnAndGivesBothLawsTurns) {
  go("350° about z");
  EXPECT_EQ(hidden(), control::kWholeTurn);
  const std::string text = answer();
  const auto& lab = dynamic_cast<const control::ControlLab&>(labs.of("control"));
  const double plain = lab.run(s.section<ControlState>(), ControlLaw::Plain)->turnedDeg.back();
  const double sign = lab.run(s.section<ControlState>(), ControlLaw::SignEta)->turnedDeg.back();
  EXPECT_GT(plain, 340.0);  // docs/math.md §5: about 351° against 10°
  EXPECT_LT(sign, 15.0);
  EXPECT_SAYS(text, format("the plain law turns the body %.1f°", plain));
  EXPECT_SAYS(text, format("sign(η_e) %.1f°", sign));
}

TEST_F(LessonSteps, VNeverIncreasesYetThePlainLawTurnsTheLongWay) {
  go("V never increases");
  EXPECT_EQ(hidden(), 0u);  // the readout shows V falling: that is the premise, not the answer
  const std::string text = answer();
  const auto& lab = dynamic_cast<const control::ControlLab&>(labs.of("control"));
  const std::shared_ptr<const control::ControlRun> run =
      lab.run(s.section<ControlState>(), ControlLaw::Plain);
  // docs/math.md §5: V(0) = k[ε_eᵀε_e + (η_e − 1)²] at rest, 350° about z: η_e = cos 175°.
  const double eta = std::cos(deg2rad(175.0));
  EXPECT_NEAR(run->V.front(), (1.0 - eta * eta) + (eta - 1.0) * (eta - 1.0), 1e-12);
  EXPECT_SAYS(text, format("V falls from %.3f", run->V.front()));
  EXPECT_EQ(run->result.maxLyapunovIncrease, 0.0);
  EXPECT_SAYS(text, format("the body turns %.1f°", run->turnedDeg.back()));
  EXPECT_SAYS(text, "4k at η_e = −1");
}

// Issue 21: the barrel roll's rest is taken mostly by the azimuth gimbal, not the inner
// roll; the answer names the rates of the run at the time shown.
TEST_F(LessonSteps, ASlowOuterRollLeavesTheRestToTheGimbalsInsideIt) {
  go("A slow outer roll");
  // What the inner roll does is the question: its angle is not in the table until revealed.
  const PlatformState& shownState = s.section<PlatformState>();
  const auto shownRun =
      dynamic_cast<const platform::PlatformLab&>(labs.of("platform")).runOf(shownState);
  const double innerDeg = shownRun->fourDeg[2][shownRun->indexAt(shownState.time)];
  char innerText[32];
  std::snprintf(innerText, sizeof innerText, "%7.1f°", innerDeg);
  EXPECT_EQ(shown().find(innerText), std::string::npos) << innerText << " in " << shown();
  const std::string text = answer();
  EXPECT_NE(shown().find(innerText), std::string::npos) << innerText << " not in " << shown();
  const auto& lab = dynamic_cast<const platform::PlatformLab&>(labs.of("platform"));
  const PlatformState& p = s.section<PlatformState>();
  const auto run = lab.runOf(p);
  const Eigen::Vector4d rates = run->sample(run->indexAt(p.time)).fourRates.value();
  const auto deg = [&](int i) { return std::abs(rad2deg(rates[i])); };
  EXPECT_GT(deg(3), 2 * deg(2)) << "the azimuth takes most of it";
  char expected[160];
  std::snprintf(expected, sizeof expected,
                "now the outer roll turns at %.0f°/s, the inner roll at %.0f°/s and the azimuth at "
                "%.0f°/s",
                deg(0), deg(2), deg(3));
  EXPECT_SAYS(text, expected);
}

TEST_F(LessonSteps, ASmallKdDrainsVSlowlyAndSettlesLater) {
  go("A small K_d");
  EXPECT_EQ(s.section<ControlState>().kd[0], 0.3);
  const std::string text = answer();
  const auto& lab = dynamic_cast<const control::ControlLab&>(labs.of("control"));
  // The steepest dV/dt = −ωᵀK_dω of the run, from the live run and from its own ω.
  const std::shared_ptr<const control::ControlRun> run =
      lab.run(s.section<ControlState>(), s.section<ControlState>().law);
  double steepest = 0.0;
  for (double v : run->Vdot) steepest = std::min(steepest, v);
  EXPECT_SAYS(text,
              format("K_d = 0.30: dV/dt, never above 0, falls to %.4f at its steepest", steepest));
  ControlState reference = s.section<ControlState>();
  reference.kd.fill(2.0);
  const std::optional<double> slow = run->settledFrom(1.0);
  const std::optional<double> fast =
      lab.run(reference, s.section<ControlState>().law)->settledFrom(1.0);
  ASSERT_TRUE(slow && fast);
  EXPECT_GT(*slow, *fast);
  EXPECT_SAYS(text, format("within 1° from t = %.1f s", *slow));
  EXPECT_SAYS(text, format("within 1° from t = %.1f s", *fast));
}

// --- interpolation ------------------------------------------------------------------------

TEST_F(LessonSteps, TheLongWayRoundHidesHowFarEachPathTurnsUntilRevealed) {
  go("The long way round");
  EXPECT_EQ(hidden(), interpolate::kTurns);
  const std::string text = answer();
  EXPECT_SAYS(text, "slerp turns 340.0°");
  EXPECT_SAYS(text, "the turn is 20.0°");
}

// --- opening, moving, ending ---------------------------------------------------------------

TEST_F(LessonSteps, OpeningStartsAtTheStepForTheCurrentSceneAndSetsItUp) {
  s = labs::stateFromJson(presetJson("gunner-80"), AppState{});
  lessons.open(s);
  EXPECT_EQ(lessons.current().title, "25° or 80°?");
  EXPECT_EQ(s.section<GunnerState>().elevationDeg,
            25.0);  // the question's 25°, not the preset's 80°

  s = labs::stateFromJson(presetJson("gimbal-zyx"), AppState{});
  lessons.open(s);
  EXPECT_STREQ(lessons.stepLab().name(), "gimbal");
  EXPECT_EQ(lessons.current().title, "One turn at a time");
  EXPECT_EQ(s.section<GimbalState>().turns, 0.0);  // the step-through starts from none
  EXPECT_EQ(s.section<GimbalState>().betaDeg, 60.0);

  // Reopened in the same scene, it goes on where it was.
  lessons.next(s);
  const int at = lessons.step();
  lessons.close();
  EXPECT_EQ(hidden(), 0u);
  lessons.open(s);
  EXPECT_EQ(lessons.step(), at);
}

TEST_F(LessonSteps, OnlyTheStepsOwnLabHidesAndRevealOrCloseShowsAll) {
  go("Straight up");
  EXPECT_EQ(labs.of("gunner").concealed(), gunner::kDofReadout | gunner::kRateFactor);
  for (const auto& lab : labs.all()) {
    if (lab->name() != std::string_view("gunner")) {
      EXPECT_EQ(lab->concealed(), 0u) << lab->name();
    }
  }
  lessons.reveal();
  EXPECT_EQ(labs.of("gunner").concealed(), 0u);
  go("Straight up");
  lessons.close();
  EXPECT_EQ(labs.of("gunner").concealed(), 0u);
  // A snapshot's labs (the registry) never hide anything.
  EXPECT_EQ(registry().of("gunner").concealed(), 0u);
}

TEST_F(LessonSteps, AfterTheLastStepNextSaysTheEndInsteadOfHidingTheAnswerAgain) {
  lessons.go(lessons.stepCount() - 1, s);
  lessons.reveal();
  lessons.next(s);
  EXPECT_TRUE(lessons.ended());
  EXPECT_EQ(lessons.step(), lessons.stepCount() - 1);
  lessons.next(s);
  EXPECT_TRUE(lessons.ended());
  for (const auto& lab : labs.all()) EXPECT_EQ(lab->concealed(), 0u);
  lessons.previous(s);
  EXPECT_FALSE(lessons.ended());
  EXPECT_EQ(lessons.step(), lessons.stepCount() - 1);
}

}  // namespace
}  // namespace gimbal::labs
