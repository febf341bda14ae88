// The state file format: round trips, partial files, and errors that say where.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "atomic_file.hpp"
#include "state_json.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;

AppState sample() {
  AppState s;
  s.scene = SceneKind::Gimbal;
  s.azimuthDeg = -12.5;
  s.elevationDeg = 80;
  s.showTarget = false;
  s.targetAzimuthDeg = 100;
  s.targetElevationDeg = -5;
  s.sequence = "zxz";
  s.alphaDeg = 40;
  s.betaDeg = 90;
  s.gammaDeg = 15;
  s.passiveMatrix = true;
  s.autoCamera = false;
  s.camera.eye = {1, 2, 3};
  s.camera.target = {0, 0, 0.5f};
  s.camera.fovYDegrees = 55;
  s.showPanels = false;
  return s;
}

void expectSame(const AppState& a, const AppState& b) {
  EXPECT_EQ(a.scene, b.scene);
  EXPECT_EQ(a.azimuthDeg, b.azimuthDeg);
  EXPECT_EQ(a.elevationDeg, b.elevationDeg);
  EXPECT_EQ(a.showTarget, b.showTarget);
  EXPECT_EQ(a.targetAzimuthDeg, b.targetAzimuthDeg);
  EXPECT_EQ(a.targetElevationDeg, b.targetElevationDeg);
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.alphaDeg, b.alphaDeg);
  EXPECT_EQ(a.betaDeg, b.betaDeg);
  EXPECT_EQ(a.gammaDeg, b.gammaDeg);
  EXPECT_EQ(a.passiveMatrix, b.passiveMatrix);
  EXPECT_EQ(a.autoCamera, b.autoCamera);
  if (!a.autoCamera) {  // an automatic camera is placed by the scene; its fields are unused
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.fovYDegrees, b.camera.fovYDegrees);
  }
  EXPECT_EQ(a.showPanels, b.showPanels);
}

std::string errorOf(const std::string& text) {
  try {
    stateFromJson(text, AppState{});
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

TEST(StateJson, RoundTripsEveryField) {
  const AppState s = sample();
  expectSame(stateFromJson(stateToJson(s), AppState{}), s);
  // A default state (auto camera) round-trips too.
  expectSame(stateFromJson(stateToJson(AppState{}), sample()), AppState{});
}

TEST(StateJson, MissingKeysKeepTheBase) {
  const AppState base = sample();
  const AppState s = stateFromJson(R"({"gunner": {"elevation": 25}})", base);
  EXPECT_EQ(s.elevationDeg, 25);
  EXPECT_EQ(s.azimuthDeg, base.azimuthDeg);
  EXPECT_EQ(s.sequence, base.sequence);
}

TEST(StateJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string e =
      errorOf("{\n  \"scene\": \"gunner\",\n  \"gunner\": {\"elevation\": 2x}\n}");
  EXPECT_NE(e.find("line 3, column"), std::string::npos) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
}

TEST(StateJson, BadValuesAreNamed) {
  EXPECT_NE(errorOf(R"({"scene": "cockpit"})").find("valid: gunner, gimbal"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gunner": {"elevation": 91}})").find("[-90, 90]"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gunner": {"elevaton": 10}})").find("unknown key \"elevaton\""),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"gimbal": {"sequence": "ZZX"}})").find("valid: XYZ"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gimbal": {"angles": [1, 2]}})").find("array of 3"), std::string::npos);
  EXPECT_NE(errorOf(R"({"panels": "yes"})").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf(R"([1, 2])").find("JSON object"), std::string::npos);
}

class StateFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("gimbal-state-test-" + std::to_string(getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(StateFile, SaveThenLoadGivesTheSameState) {
  const std::string path = (dir / "s.json").string();
  saveStateFile(path, sample());
  expectSame(loadStateFile(path, AppState{}), sample());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(StateFile, CorruptFileNamesThePathAndKeepsNothingHalfApplied) {
  const std::string path = (dir / "bad.json").string();
  writeFileAtomically(path, "{\"gunner\": {\"elevation\": 10}, \"scene\": ");
  try {
    loadStateFile(path, sample());
    FAIL() << "expected a StateError";
  } catch (const StateError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(loadStateFile((dir / "missing.json").string(), sample()), StateError);
}

TEST_F(StateFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const std::string path = (dir / "keep.json").string();
  writeFileAtomically(path, "old");
  EXPECT_THROW(writeFileAtomically((dir / "no-such-dir" / "x.json").string(), "new"), FileError);
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace gimbal
