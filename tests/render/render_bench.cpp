// Costs of a 1280×720 snapshot: context creation, one frame with panels (with the sky and
// ground kept from the frame before, and shaded anew), PNG encoding.
// Run: build/tests/render/render_bench
#include <benchmark/benchmark.h>
#include <imgui.h>
#include <stb_image_write.h>

#include "backends/gl_context.hpp"
#include "render/headless_renderer.hpp"
#include "render/image.hpp"

namespace {

using gimbal::render::HeadlessRenderer;
using gimbal::render::Image;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

gimbal::scene::Scene benchScene() {
  gimbal::scene::Scene scene;
  auto mesh = std::make_shared<gimbal::scene::Mesh>();
  // A fan of 64 triangles: enough to exercise the mesh pass without a scene builder.
  mesh->vertices.push_back({{0, 0, 2}, {0, 0, 1}, {0.8f, 0.2f, 0.2f}});
  for (int i = 0; i <= 64; ++i) {
    const float angle = static_cast<float>(i) / 64 * 6.2831853f;
    mesh->vertices.push_back(
        {{2 * std::cos(angle), 2 * std::sin(angle), 1}, {0, 0, 1}, {0.8f, 0.2f, 0.2f}});
    if (i > 0) {
      mesh->indices.insert(mesh->indices.end(),
                           {0u, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
    }
  }
  scene.meshes.push_back({mesh, Eigen::Matrix4f::Identity(), {}});
  scene.lines.push_back({{{{0, 0, 0}, {1, 1, 0, 1}}, {{0, 0, 6}, {1, 1, 0, 1}}}, 3, false, "axis"});
  scene.labels.push_back({{0, 0, 6}, "azimuth axis", {1, 1, 1, 1}});
  return scene;
}

const std::function<void()> kPanels = [] {
  ImGui::Begin("Gunner");
  ImGui::Text("Azimuth 30°  Elevation 25°");
  ImGui::PushFont(gimbal::render::Overlay::bigFont());
  ImGui::Text("Effective DOF 2");
  ImGui::PopFont();
  ImGui::End();
};

void BM_CreateOsMesaRenderer(benchmark::State& state) {
  for (auto _ : state) {
    std::string error;
    auto renderer = HeadlessRenderer::create(gimbal::backends::Backend::OSMesa, error);
    if (!renderer) state.SkipWithError(error.c_str());
  }
}
BENCHMARK(BM_CreateOsMesaRenderer)->Unit(benchmark::kMillisecond)->UseRealTime();

// OSMesa only: a process uses one headless library (gl_context.hpp), and EGL gives the
// same llvmpipe context.
void BM_Frame(benchmark::State& state) {
  std::string error;
  auto renderer = HeadlessRenderer::create(gimbal::backends::Backend::OSMesa, error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  const gimbal::scene::Scene scene = benchScene();
  for (auto _ : state) {
    Image image = renderer->render(scene, kWidth, kHeight, {}, &kPanels, error);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_Frame)->Unit(benchmark::kMillisecond)->UseRealTime();

// As BM_Frame, but the camera moves a little every frame, so the sky and ground are shaded
// each time instead of copied back (Renderer::draw keeps them for an unchanged camera).
void BM_FrameMovingCamera(benchmark::State& state) {
  std::string error;
  auto renderer = HeadlessRenderer::create(gimbal::backends::Backend::OSMesa, error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  gimbal::scene::Scene scene = benchScene();
  for (auto _ : state) {
    scene.camera.eye.x() += 1e-3f;
    Image image = renderer->render(scene, kWidth, kHeight, {}, &kPanels, error);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_FrameMovingCamera)->Unit(benchmark::kMillisecond)->UseRealTime();

Image benchImage() {
  std::string error;
  auto renderer = HeadlessRenderer::create(gimbal::backends::Backend::OSMesa, error);
  return renderer ? renderer->render(benchScene(), kWidth, kHeight, {}, &kPanels, error) : Image{};
}

void BM_EncodePng(benchmark::State& state) {
  const Image image = benchImage();
  std::string bytes, error;
  for (auto _ : state) {
    if (!gimbal::render::encodePng(image, bytes, error)) state.SkipWithError(error.c_str());
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

// The baseline docs/platform.md (Headless contexts) measured: stb at its default compression.
void BM_EncodePngStbDefault(benchmark::State& state) {
  const Image image = benchImage();
  std::size_t size = 0;
  for (auto _ : state) {
    size = 0;
    stbi_write_png_to_func(
        [](void* context, void*, int bytes) { *static_cast<std::size_t*>(context) += bytes; },
        &size, image.width, image.height, 4, image.rgba.data(), image.width * 4);
  }
  state.counters["bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_EncodePngStbDefault)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
