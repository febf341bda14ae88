// Issue 20, items 1 and 2: no file lost to an output path, no write error ignored. Every case
// runs gimbal-lab as a real process. The devices are made in a temporary directory with
// mknod (as root; a case that cannot make one is skipped and says why), never /dev's own.
// A refused target is refused before the first frame is drawn; only the closed-stdout
// snapshot renders.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "files/atomic_file.hpp"
#include "run_command.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::StandardOutput;

// The major and minor numbers of Linux's memory devices (Documentation/admin-guide/devices.txt).
constexpr unsigned kNullMinor = 3;
constexpr unsigned kFullMinor = 7;

const std::vector<std::string> kConvert = {"convert", "--from", "euler:ZYX", "--to",
                                           "all",     "40",     "90",        "15"};
const std::vector<std::string> kSimulations[] = {
    {"simulate", "rates", "--omega", "0.01", "10", "0.01", "--start", "ZYX", "0", "80", "0",
     "--step", "0.001", "--duration", "20"},
    {"simulate", "control", "--inertia", "1",          "2",          "3", "--k", "1",
     "--kd",     "2",       "--start",   "axis-angle", "0",          "0", "1",   "350",
     "--law",    "plain",   "--step",    "0.001",      "--duration", "20"},
    {"simulate", "interpolate", "--from", "euler:ZYX", "0", "85", "0", "--to", "euler:ZYX", "170",
     "85", "-170", "--samples", "20000"},
    {"simulate", "platform", "--path", "pitch-over", "--duration", "18", "--step", "0.001"},
};

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("gimbal-output-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A character device like /dev/null (minor 3) or /dev/full (minor 7), made here.
  std::string device(const std::string& name, unsigned minor) {
    const std::string p = path(name);
    if (::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, minor)) != 0) {
      skipReason_ = "mknod " + p + ": " + std::strerror(errno);
      return "";
    }
    return p;
  }

  static CommandResult run(const std::vector<std::string>& args, const StandardOutput& out = {}) {
    return test::runCommand(GIMBAL_LAB_EXE, args, out);
  }

  // The refusal: status 2, one line naming `part`, nothing on stdout.
  static void expectRefused(const std::vector<std::string>& args, const std::string& part) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }

  fs::path dir_;
  std::string skipReason_;
};

TEST_F(OutputFiles, SnapshotRefusesAFifoADeviceAndADirectoryAndLeavesThemAsTheyWere) {
  const std::string fifo = path("fifo.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefused({"snapshot", "--preset", "gunner-25", "-o", fifo},
                "cannot write " + fifo + ": not a regular file");
  EXPECT_TRUE(fs::is_fifo(fifo));

  const std::string dir = path("a-directory");
  fs::create_directory(dir);
  expectRefused({"snapshot", "--preset", "gunner-25", "-o", dir}, "not a regular file");
  EXPECT_TRUE(fs::is_directory(dir));

  // A sweep's frame that is a FIFO is refused before the first frame is drawn.
  const std::string frames = path("frames");
  fs::create_directory(frames);
  ASSERT_EQ(::mkfifo((frames + "/frame-0002.png").c_str(), 0600), 0);
  expectRefused({"snapshot", "--preset", "gunner-25", "--sweep", "elevation:0:4:1", "-o", frames},
                "frame-0002.png: not a regular file");
  EXPECT_FALSE(fs::exists(frames + "/frame-0000.png"));

  const std::string null = device("null.png", kNullMinor);
  if (null.empty()) GTEST_SKIP() << skipReason_;
  expectRefused({"snapshot", "--preset", "gunner-25", "-o", null}, "not a regular file");
  expectRefused({"window", "--frames", "3", "--screenshot", null}, "not a regular file");
  EXPECT_TRUE(fs::is_character_file(null)) << "the device was replaced";
}

TEST_F(OutputFiles, ALinkToADeviceIsRefusedAndALinkThatLoopsIsNamed) {
  const std::string fifo = path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, path("to-fifo.png"));
  expectRefused({"snapshot", "--preset", "gunner-25", "-o", path("to-fifo.png")},
                "not a regular file");
  EXPECT_TRUE(fs::is_symlink(path("to-fifo.png")));
  EXPECT_TRUE(fs::is_fifo(fifo));

  fs::create_symlink("b.png", path("a.png"));
  fs::create_symlink("a.png", path("b.png"));
  expectRefused({"snapshot", "--preset", "gunner-25", "-o", path("a.png")},
                "cannot follow the link: Too many levels of symbolic links");
}

// A link is followed: the file it points to is replaced (keeping its permissions), the link
// stays a link; a link to a name that does not exist yet creates that file.
TEST_F(OutputFiles, WritesFollowLinksAndKeepThePermissions) {
  const std::string real = path("real.json");
  writeFileAtomically(real, "old");
  ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
  fs::create_symlink("real.json", path("link.json"));
  writeFileAtomically(path("link.json"), "new");
  EXPECT_TRUE(fs::is_symlink(path("link.json")));
  EXPECT_EQ(readFile(real, 100), "new");
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);

  fs::create_directory(path("sub"));
  fs::create_symlink("sub/../sub/later.json", path("dangling.json"));
  writeFileAtomically(path("dangling.json"), "made");
  EXPECT_EQ(readFile(path("sub/later.json"), 100), "made");
  EXPECT_TRUE(fs::is_symlink(path("dangling.json")));
  EXPECT_EQ(std::distance(fs::directory_iterator(path("sub")), fs::directory_iterator()), 1)
      << "a temporary was left behind";
}

// A full disk (a device like /dev/full) or a closed stdout: one line, a non-zero status, and
// the run ends at the first failed write instead of computing to the end.
TEST_F(OutputFiles, EveryCommandThatPrintsFailsOnAFullOrClosedStdout) {
  const std::string full = device("full", kFullMinor);
  std::vector<std::vector<std::string>> commands = {kConvert, {"snapshot", "--list-presets"}};
  commands.insert(commands.end(), std::begin(kSimulations), std::end(kSimulations));
  for (const auto& args : commands) {
    const std::string shown = args[0] + " " + args[1];
    const CommandResult closed = run(args, {StandardOutput::Kind::kClosed, ""});
    EXPECT_EQ(closed.exitCode, 1) << shown;
    EXPECT_EQ(closed.err, "gimbal-lab: cannot write the output: Bad file descriptor\n") << shown;
    if (full.empty()) continue;
    const CommandResult r = run(args, {StandardOutput::Kind::kFile, full});
    EXPECT_EQ(r.exitCode, 1) << shown;
    EXPECT_EQ(r.err, "gimbal-lab: cannot write the output: No space left on device\n") << shown;
  }
  if (full.empty()) GTEST_SKIP() << "the closed stdout was tested; " << skipReason_;
}

// A closed stdout must not let a file the command opens take descriptor 1 and receive the
// output: the PNG is whole, and the one line says the output could not be written.
TEST_F(OutputFiles, AClosedStdoutDoesNotEndUpInTheFileWritten) {
  const std::string png = path("x.png");
  const CommandResult r =
      run({"snapshot", "--preset", "gunner-25", "-o", png}, {StandardOutput::Kind::kClosed, ""});
  EXPECT_EQ(r.err, "gimbal-lab: cannot write the output: Bad file descriptor\n");
  std::ifstream in(png, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  ASSERT_GT(text.size(), 8u);
  EXPECT_EQ(text.substr(1, 3), "PNG");
  EXPECT_EQ(text.find("wrote"), std::string::npos) << "the command's message is in the PNG";
  EXPECT_EQ(text.substr(text.size() - 8, 4), "IEND");
}

}  // namespace
}  // namespace gimbal
