// The headless backends: their names, OSMesa and EGL giving the same bytes (EGL in a
// fresh render_peer process), and Auto falling back and naming every backend that failed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "backends/gl_context.hpp"
#include "render/headless_renderer.hpp"
#include "render/image.hpp"
#include "test_scene.hpp"

namespace gimbal::render {
namespace {

using test::cubeScene;
using test::kHeight;
using test::kWidth;

TEST(HeadlessBackends, NamesParseBack) {
  for (auto backend :
       {backends::Backend::Auto, backends::Backend::OSMesa, backends::Backend::EGL}) {
    std::string lower = backends::backendName(backend);
    for (char& c : lower) c = static_cast<char>(std::tolower(c));
    backends::Backend parsed = backends::Backend::Auto;
    EXPECT_TRUE(backends::parseBackend(lower, parsed));
    EXPECT_EQ(parsed, backend);
  }
  backends::Backend parsed;
  EXPECT_FALSE(backends::parseBackend("vulkan", parsed));
}

struct PeerResult {
  int status = -1;
  std::string output;  // stdout and stderr: the backend's name, or the error
  std::vector<std::uint8_t> rgba;
};

// Renders test::fullScene() in a fresh process (render_peer) with the given libraries.
PeerResult runPeer(const std::string& backend, const std::string& osmesaLibrary = "libOSMesa.so.8",
                   const std::string& eglLibrary = "libEGL.so.1") {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("gimbal-peer-" + backend + "-" + std::to_string(getpid()) + ".rgba"))
                              .string();
  const std::string command = std::string(RENDER_PEER) + " " + backend + " " + osmesaLibrary + " " +
                              eglLibrary + " " + out + " 2>&1";
  PeerResult result;
  std::FILE* pipe = popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  result.status = pipe ? pclose(pipe) : -1;
  std::ifstream in(out, std::ios::binary);
  result.rgba.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  return result;
}

constexpr std::size_t kImageBytes = static_cast<std::size_t>(kWidth) * kHeight * 4;

TEST(HeadlessBackends, OsMesaAndEglGiveTheSameBytes) {
  const PeerResult osmesa = runPeer("osmesa");
  const PeerResult egl = runPeer("egl");
  EXPECT_EQ(osmesa.output, "OSMesa\n");
  EXPECT_EQ(egl.output, "EGL\n");
  EXPECT_EQ(osmesa.rgba.size(), kImageBytes);
  EXPECT_TRUE(osmesa.rgba == egl.rgba) << "the OSMesa and EGL images differ";
}

TEST(HeadlessBackends, AutoFallsBackToEglWithoutOsMesa) {
  const PeerResult peer = runPeer("auto", "libOSMesa-missing.so.8");
  EXPECT_EQ(peer.status, 0) << peer.output;
  EXPECT_EQ(peer.output, "EGL\n");
  EXPECT_EQ(peer.rgba.size(), kImageBytes);
}

TEST(HeadlessBackends, AutoNamesEveryBackendThatFailed) {
  const PeerResult peer = runPeer("auto", "libOSMesa-missing.so.8", "libEGL-missing.so.1");
  EXPECT_NE(peer.status, 0);
  const std::string& error = peer.output;
  EXPECT_NE(error.find("OSMesa: libOSMesa-missing.so.8"), std::string::npos) << error;
  EXPECT_NE(error.find("EGL: libEGL-missing.so.1"), std::string::npos) << error;
  EXPECT_TRUE(peer.rgba.empty());
}

}  // namespace
}  // namespace gimbal::render
