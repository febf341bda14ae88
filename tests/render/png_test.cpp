// PNG files: round trips through an independent decoder (stb_image), RGB for opaque images,
// and unwritable paths that fail clearly and leave no file.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/image.hpp"

namespace gimbal::render {
namespace {

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory = std::filesystem::temp_directory_path() /
                ("gimbal-png-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                 "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
  }
  void TearDown() override { std::filesystem::remove_all(directory); }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  // Every byte different from its neighbours, so the filter and deflate both matter.
  static Image pattern() {
    Image image;
    image.width = 37;
    image.height = 23;
    for (int i = 0; i < image.width * image.height * 4; ++i) {
      image.rgba.push_back(static_cast<std::uint8_t>((i * 7919) >> 3));
    }
    return image;
  }

  std::filesystem::path directory;
};

TEST_F(PngTest, RoundTripsThroughAnIndependentDecoder) {
  const Image image = pattern();
  const std::string path = (directory / "out.png").string();
  std::string error;
  ASSERT_TRUE(writePng(image, path, error)) << error;
  int width = 0, height = 0, channels = 0;
  stbi_uc* decoded = stbi_load(path.c_str(), &width, &height, &channels, 4);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(width, image.width);
  EXPECT_EQ(height, image.height);
  EXPECT_EQ(channels, 4);
  EXPECT_EQ(std::vector<std::uint8_t>(decoded, decoded + image.rgba.size()), image.rgba);
  stbi_image_free(decoded);
  EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});
}

TEST_F(PngTest, OpaqueImagesAreWrittenAsRgbAndDecodeToTheSameRgba) {
  Image image = pattern();
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  const std::string path = (directory / "opaque.png").string();
  std::string error;
  ASSERT_TRUE(writePng(image, path, error)) << error;
  int width = 0, height = 0, channels = 0;
  stbi_uc* decoded = stbi_load(path.c_str(), &width, &height, &channels, 4);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(channels, 3);
  EXPECT_EQ(std::vector<std::uint8_t>(decoded, decoded + image.rgba.size()), image.rgba);
  stbi_image_free(decoded);
}

TEST_F(PngTest, UnwritablePathsFailClearlyAndLeaveNoFile) {
  std::string error;
  const std::string missingDirectory = (directory / "no-such-dir" / "out.png").string();
  EXPECT_FALSE(writePng(pattern(), missingDirectory, error));
  EXPECT_NE(error.find(missingDirectory), std::string::npos) << error;
  // A directory in the way: the temporary file is written, then the rename fails.
  std::filesystem::create_directory(directory / "taken");
  error.clear();
  EXPECT_FALSE(writePng(pattern(), (directory / "taken").string(), error));
  EXPECT_NE(error.find("taken"), std::string::npos) << error;
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
}

TEST_F(PngTest, EmptyImageIsAnError) {
  std::string error;
  EXPECT_FALSE(writePng(Image{}, (directory / "empty.png").string(), error));
  EXPECT_FALSE(error.empty());
  EXPECT_TRUE(entries().empty());
}

}  // namespace
}  // namespace gimbal::render
