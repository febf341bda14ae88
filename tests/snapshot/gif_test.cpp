// Animated GIFs (`snapshot --sweep ... -o NAME.gif`, render/gif.hpp), decoded by giflib and
// by an independent decoder (PIL, gif_peer.py): the frames, size, delays and loop count
// asked for; each frame within 32 dB PSNR of the PNG the same sweep writes; a pixel that does
// not change between two frames keeps its colour exactly; and bad input refused with one
// line, status 2 and no file.
#include "render/gif.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "gif_decode.hpp"
#include "image_compare.hpp"
#include "run_command.hpp"
#include "snapshot_fixture.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::DecodedGif;
using test::decodeGif;
using test::psnr;
using test::RgbaImage;

#define EXPECT_SAYS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(GifFrameDelay, RoundsEachFrameAndKeepsTheWholeInTime) {
  EXPECT_EQ(render::gifFrameDelay(0, 25), 4);
  EXPECT_EQ(render::gifFrameDelay(7, 50), 2);
  int total = 0;
  for (int i = 0; i < 30; ++i) {
    const int d = render::gifFrameDelay(i, 30);
    EXPECT_TRUE(d == 3 || d == 4) << d;
    total += d;
  }
  EXPECT_EQ(total, 100);  // 30 frames at 30 fps: one second
}

class Gif : public test::SnapshotFixture {
 protected:
  Gif() : SnapshotFixture("gif") {}
};

const std::vector<std::string> kSweep = {"--preset", "gunner-25", "--sweep",  "elevation:0:90:30",
                                         "--width",  "320",       "--height", "180"};

std::vector<std::string> with(std::vector<std::string> args, std::vector<std::string> more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST_F(Gif, ASweepIsOneLoopingGifWhoseFramesAreThePngFramesWithin32Decibels) {
  const CommandResult gif = snapshot(with(kSweep, {"-o", path("sweep.gif")}));
  ASSERT_EQ(gif.exitCode, 0) << gif.err;
  EXPECT_SAYS(gif.out, "wrote " + path("sweep.gif") + " (4 frames at 25 fps, looping, 320x180, ");
  const CommandResult pngs = snapshot(with(kSweep, {"-o", path("frames")}));
  ASSERT_EQ(pngs.exitCode, 0) << pngs.err;

  const DecodedGif d = decodeGif(path("sweep.gif"));
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 180);
  EXPECT_TRUE(d.loops);
  ASSERT_EQ(d.frames.size(), 4u);
  EXPECT_EQ(d.delays, std::vector<int>(4, 4));
  std::vector<RgbaImage> png;
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame-%04d.png", i);
    png.push_back(test::loadPng(path(name)));
    EXPECT_GE(psnr(d.frames[i], png[i]), 32.0) << "frame " << i;
  }
  // No dithering: where the PNGs of the first and last frame agree, so do the GIF's, to the
  // bit; and the sweep moves something.
  std::size_t moved = 0, still = 0;
  for (std::size_t p = 0; p < png[0].rgba.size(); p += 4) {
    const bool same = std::equal(&png[0].rgba[p], &png[0].rgba[p] + 3, &png[3].rgba[p]);
    if (!same) {
      ++moved;
      continue;
    }
    ++still;
    ASSERT_TRUE(std::equal(&d.frames[0].rgba[p], &d.frames[0].rgba[p] + 3, &d.frames[3].rgba[p]))
        << "pixel " << p / 4 << " is still in the PNGs but changes in the GIF";
  }
  EXPECT_GT(moved, 1000u);
  EXPECT_GT(still, 1000u);

  // PIL, an independent decoder, reads the same animation.
  const CommandResult peer =
      test::runCommand("/usr/bin/python3", {GIF_PEER, path("sweep.gif"), path("frames")});
  ASSERT_EQ(peer.exitCode, 0) << peer.err;
  const nlohmann::json pil = nlohmann::json::parse(peer.out);
  EXPECT_EQ(pil["frames"], 4);
  EXPECT_EQ(pil["width"], 320);
  EXPECT_EQ(pil["loop"], 0);  // forever
  EXPECT_EQ(pil["durations"], nlohmann::json::array({40, 40, 40, 40}));
  for (const auto& db : pil["psnr"]) {  // null: identical
    EXPECT_TRUE(db.is_null() || db.get<double>() >= 32.0) << pil.dump();
  }
}

TEST_F(Gif, BounceFpsAndOnceAreKept) {
  const CommandResult r =
      snapshot(with(kSweep, {"--bounce", "--fps", "10", "--once", "-o", path("b.gif")}));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const DecodedGif d = decodeGif(path("b.gif"));
  ASSERT_EQ(d.frames.size(), 6u);  // 0, 30, 60, 90, 60, 30
  EXPECT_FALSE(d.loops);
  EXPECT_EQ(d.delays, std::vector<int>(6, 10));
  EXPECT_EQ(psnr(d.frames[1], d.frames[5]), INFINITY);  // 30° both ways
  EXPECT_EQ(psnr(d.frames[2], d.frames[4]), INFINITY);
  EXPECT_LT(psnr(d.frames[0], d.frames[3]), 40.0);
}

TEST_F(Gif, BadInputIsOneLineStatusTwoAndNoFile) {
  // A character device of our own in the temporary directory: never a real one.
  ASSERT_EQ(::mknod(path("device.gif").c_str(), S_IFCHR | 0600, makedev(1, 3)), 0);
  fs::create_directories(path("folder.gif"));
  const struct {
    std::vector<std::string> args;
    const char* says;
  } cases[] = {
      {with(kSweep, {"--fps", "0", "-o", path("x.gif")}), "--fps must be within 1..50"},
      {with(kSweep, {"--fps", "-1", "-o", path("x.gif")}), "--fps must be within 1..50"},
      {with(kSweep, {"--fps", "51", "-o", path("x.gif")}), "--fps must be within 1..50"},
      {with(kSweep, {"--fps", "2.5", "-o", path("x.gif")}), "--fps"},
      {{"--preset", "gunner-25", "-o", path("x.gif")}, "a GIF is an animation"},
      {with(kSweep, {"--fps", "10", "-o", path("x.png")}), "are for an animated GIF"},
      {with(kSweep, {"--once", "--loop", "-o", path("x.gif")}), "excludes"},
      {with(kSweep, {"-o", path("missing/x.gif")}), "is not an existing, writable directory"},
      {with(kSweep, {"-o", path("device.gif")}), "device.gif"},
      {with(kSweep, {"-o", path("folder.gif")}), "folder.gif"},
      {{"--preset", "gunner-25", "--sweep", "elevation:0:90:0.5", "-o", path("x.gif")},
       "181 frames of 1280x720 is 166.8 million pixels; the limit is 150 million"},
  };
  for (const auto& c : cases) {
    const CommandResult r = snapshot(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args.back() << ": " << r.err;
    EXPECT_SAYS(r.err, c.says);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(path("x.gif")));
  EXPECT_FALSE(fs::exists(path("x.png")));
  EXPECT_TRUE(fs::is_character_file(path("device.gif")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

}  // namespace
}  // namespace gimbal
