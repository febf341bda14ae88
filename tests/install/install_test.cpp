// `cmake --install` into a temporary prefix, the prefix then moved elsewhere as a USB stick
// or a copied folder would be, and `make package`'s .deb: the installed program runs from
// there with the font beside it, and the desktop's files pass Debian's own validators.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "image_compare.hpp"
#include "run_command.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;

const std::string kAppId = "io.github.gimballab.GimbalLab";

// A folder of this process's own (two builds' tests may run at once on one machine).
fs::path freshFolder(const std::string& name) {
  const fs::path folder =
      fs::temp_directory_path() / ("gimbal-lab-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The build's install, in a fresh temporary folder per test, moved from where it was
// installed: nothing may depend on the prefix it was installed to.
class InstalledCopy : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = freshFolder("install");
    const test::CommandResult r = test::runCommand(
        CMAKE_COMMAND, {"--install", BUILD_DIR, "--prefix", (root_ / "installed").string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    fs::rename(root_ / "installed", root_ / "moved");
    prefix_ = root_ / "moved";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string path(const std::string& relative) const { return (prefix_ / relative).string(); }
  fs::path fontPath() const { return prefix_ / "share/gimbal-lab/fonts/DejaVuSans.ttf"; }

  // gunner-80 rendered by the installed executable, against its golden.
  test::ImageDifference snapshotAgainstGolden(const std::string& name) {
    const std::string png = (root_ / (name + ".png")).string();
    const test::CommandResult r = test::runCommand(
        path("bin/gimbal-lab"),
        {"snapshot", "--preset", "gunner-80", "--width", "1280", "--height", "720", "-o", png});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return test::compareImages(test::loadPng(png),
                               test::loadPng(std::string(GOLDEN_DIR) + "/gunner-80.png"));
  }

  fs::path root_;
  fs::path prefix_;
};

TEST_F(InstalledCopy, RendersTheGoldenFromAnotherFolder) {
  const test::ImageDifference d = snapshotAgainstGolden("installed");
  ASSERT_TRUE(d.sameSize);
  // The same executable and font as the golden test's, so the same bytes.
  EXPECT_EQ(d.maxChannel, 0);

  // Nor could it have found anything through the source tree: it does not name it.
  std::ifstream in(path("bin/gimbal-lab"), std::ios::binary);
  const std::string executable((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  EXPECT_EQ(executable.find(SOURCE_DIR), std::string::npos);
}

// The installed font is the one used: another font in its place changes the text's pixels;
// with none there the system's DejaVu Sans (the same file) gives the golden again.
TEST_F(InstalledCopy, DrawsWithTheFontBesideIt) {
  fs::copy_file("/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf", fontPath(),
                fs::copy_options::overwrite_existing);
  const test::ImageDifference other = snapshotAgainstGolden("other-font");
  ASSERT_TRUE(other.sameSize);
  EXPECT_GT(other.meanChannel, 1.0) << "a monospaced font left the panels' pixels as they were";

  fs::remove(fontPath());
  EXPECT_EQ(snapshotAgainstGolden("system-font").maxChannel, 0);
}

TEST_F(InstalledCopy, DesktopEntryAndMetainfoValidate) {
  const test::CommandResult desktop =
      test::runCommand(DESKTOP_FILE_VALIDATE, {path("share/applications/" + kAppId + ".desktop")});
  EXPECT_EQ(desktop.exitCode, 0) << desktop.out << desktop.err;
  EXPECT_EQ(desktop.out + desktop.err, "") << "desktop-file-validate has hints or warnings";

  const std::string metainfo = path("share/metainfo/" + kAppId + ".metainfo.xml");
  const test::CommandResult appstream =
      test::runCommand(APPSTREAMCLI, {"validate", "--no-net", "--explain", metainfo});
  EXPECT_EQ(appstream.exitCode, 0) << appstream.out << appstream.err;

  // The release it lists is the executable's version.
  const test::CommandResult version = test::runCommand(path("bin/gimbal-lab"), {"--version"});
  std::smatch number;
  ASSERT_TRUE(std::regex_search(version.out, number, std::regex("[0-9]+\\.[0-9]+\\.[0-9]+")));
  std::ifstream in(metainfo);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<release version=\"" + number.str() + "\""), std::string::npos) << xml;
}

TEST_F(InstalledCopy, IconsHaveTheirSizes) {
  EXPECT_TRUE(fs::exists(path("share/icons/hicolor/scalable/apps/" + kAppId + ".svg")));
  for (const int size : {48, 64, 128, 256}) {
    const std::string side = std::to_string(size);
    const test::RgbaImage icon = test::loadPng(
        path("share/icons/hicolor/" + side + "x" + side + "/apps/" + kAppId + ".png"));
    EXPECT_EQ(icon.width, size);
    EXPECT_EQ(icon.height, size);
  }
}

// The man page is made from --help: every command is in it, and the page's non-ASCII
// letters (ε, β, °) survive into what man prints.
TEST_F(InstalledCopy, ManPageListsEveryCommand) {
  const test::CommandResult man = test::runCommand(
      "/usr/bin/env", {"LC_ALL=C.UTF-8", "MANWIDTH=100", MAN_EXECUTABLE, "--warnings", "-l",
                       path("share/man/man1/gimbal-lab.1.gz")});
  ASSERT_EQ(man.exitCode, 0) << man.err;
  EXPECT_EQ(man.err, "") << "groff warned";
  for (const char* expected : {"convert", "snapshot", "simulate", "window", "lessons", "FILES",
                               "share/gimbal-lab/fonts/DejaVuSans.ttf", "gimbal lock at β = 90°",
                               "ε = (0.50, 0, 0, 0.87)"}) {
    EXPECT_NE(man.out.find(expected), std::string::npos) << expected << " in\n" << man.out;
  }
}

// The .deb (make package): what it installs, and its dependencies as Debian's package names.
TEST(Package, ListsTheInstallAndDebianDependencies) {
  const fs::path out = freshFolder("package");
  const test::CommandResult cpack = test::runCommand(
      CPACK_COMMAND,
      {"--config", std::string(BUILD_DIR) + "/CPackConfig.cmake", "-B", out.string()});
  ASSERT_EQ(cpack.exitCode, 0) << cpack.out << cpack.err;
  fs::path deb;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().extension() == ".deb") deb = entry.path();
  }
  ASSERT_FALSE(deb.empty()) << "no .deb in " << out;

  const test::CommandResult contents = test::runCommand(DPKG_DEB, {"--contents", deb.string()});
  ASSERT_EQ(contents.exitCode, 0) << contents.err;
  const std::vector<std::string> files = {
      "./usr/bin/gimbal-lab",
      "./usr/share/gimbal-lab/fonts/DejaVuSans.ttf",
      "./usr/share/gimbal-lab/lessons/01-gunner.toml",
      "./usr/share/applications/" + kAppId + ".desktop",
      "./usr/share/metainfo/" + kAppId + ".metainfo.xml",
      "./usr/share/icons/hicolor/256x256/apps/" + kAppId + ".png",
      "./usr/share/man/man1/gimbal-lab.1.gz"};
  for (const std::string& file : files) {
    EXPECT_NE(contents.out.find(file), std::string::npos) << file << " not in\n" << contents.out;
  }

  const test::CommandResult depends =
      test::runCommand(DPKG_DEB, {"--field", deb.string(), "Depends"});
  ASSERT_EQ(depends.exitCode, 0) << depends.err;
  for (const char* package : {"libglfw3", "libpng16-16", "libgif7", "libimagequant0",
                              "libtomlplusplus3", "libosmesa6", "libegl1", "libgl1-mesa-dri"}) {
    EXPECT_NE(depends.out.find(package), std::string::npos) << package << " not in " << depends.out;
  }

  // What it unpacks runs: the stripped executable draws the golden with its own font.
  const fs::path unpacked = out / "unpacked";
  ASSERT_EQ(test::runCommand(DPKG_DEB, {"--extract", deb.string(), unpacked.string()}).exitCode, 0);
  const std::string png = (out / "packaged.png").string();
  const test::CommandResult snapshot = test::runCommand(
      (unpacked / "usr/bin/gimbal-lab").string(),
      {"snapshot", "--preset", "gunner-80", "--width", "1280", "--height", "720", "-o", png});
  ASSERT_EQ(snapshot.exitCode, 0) << snapshot.err;
  EXPECT_EQ(test::compareImages(test::loadPng(png),
                                test::loadPng(std::string(GOLDEN_DIR) + "/gunner-80.png"))
                .maxChannel,
            0);
  fs::remove_all(out);
}

// The Debian packages a command of the Makefile installs (make print-packages).
std::set<std::string> packagesOf(const std::string& command) {
  const test::CommandResult r = test::runCommand(
      MAKE_EXECUTABLE, {"-s", "-C", SOURCE_DIR, "print-packages", "WHAT=" + command});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::istringstream words(r.out);
  return {std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
}

// A teacher's `make run` builds and starts the window: no browser, compiler toolchain for
// the page or the sanitizers, Node.js or test framework is downloaded for it.
TEST(MakeRun, InstallsOnlyWhatTheWindowNeeds) {
  const std::set<std::string> run = packagesOf("run");
  ASSERT_FALSE(run.empty());
  for (const char* testTool :
       {"emscripten", "chromium", "firefox-esr", "clang-14", "nodejs", "npm", "libgtest-dev",
        "libbenchmark-dev", "xvfb", "python3-scipy", "help2man"}) {
    EXPECT_EQ(run.count(testTool), 0u) << testTool;
  }
  // What the window's build finds (cmake/Dependencies.cmake) is there.
  for (const char* needed :
       {"cmake", "ninja-build", "libeigen3-dev", "libimgui-dev", "libglfw3-dev", "libosmesa6-dev",
        "libtomlplusplus-dev", "fonts-dejavu-core"}) {
    EXPECT_EQ(run.count(needed), 1u) << needed;
  }
  // Each larger command installs all of it, and more.
  for (const char* command : {"web", "package", "test", "sanitize"}) {
    const std::set<std::string> more = packagesOf(command);
    for (const std::string& package : run)
      EXPECT_EQ(more.count(package), 1u) << command << ": " << package;
    EXPECT_GT(more.size(), run.size()) << command;
  }
}

}  // namespace
}  // namespace gimbal
