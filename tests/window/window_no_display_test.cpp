// The window without a display: it says so, and lists the presets all the same.
#include "labs/gunner/gunner_state.hpp"
#include "labs/state_file.hpp"
#include "window_fixture.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using namespace test;

// Runs without an X server: the ctest entry does not wrap this one in xvfb-run, and the
// variables are removed anyway.
TEST(WindowNoDisplay, SaysSoAndExitsWithStatusTwo) {
  const std::string dir =
      fs::temp_directory_path() / ("gimbal-nodisplay-" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, std::vector<std::string>{"window", "--preset", "gunner-25"},
        // The window's options need no command word.
        std::vector<std::string>{"--preset", "gunner-80", "--scale", "2"}}) {
    AppProcess app(GIMBAL_LAB_EXE, args, {{}, {"DISPLAY", "WAYLAND_DISPLAY"}}, dir + "/app");
    const std::optional<int> status = app.waitFor(10);
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 2);
    EXPECT_EQ(app.err(),
              "no display found (DISPLAY/WAYLAND_DISPLAY unset); use 'gimbal-lab snapshot' or run "
              "under xvfb-run\n");
    EXPECT_EQ(app.out(), "");
  }
  fs::remove_all(dir);
}

TEST(WindowNoDisplay, ListsThePresetsWithOrWithoutTheCommandWord) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--list-presets"},
        std::vector<std::string>{"window", "--list-presets"}}) {
    const test::CommandResult r = test::runCommand(GIMBAL_LAB_EXE, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const test::CommandResult snapshot =
        test::runCommand(GIMBAL_LAB_EXE, {"snapshot", "--list-presets"});
    EXPECT_EQ(r.out, snapshot.out);
    EXPECT_NE(r.out.find("gunner-80\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace gimbal
