// The classroom layout without GL: at the window sizes and font scales of a projector, a
// laptop, a screen, a tablet and a phone, every preset's subject is inside the scene's
// viewport beside the sidebar (or above the sheet) and fills it, and its labels neither
// overlap nor leave that viewport.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "bare_imgui.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "render/camera.hpp"
#include "render/label_layout.hpp"
#include "scene/high_contrast.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

struct Size {
  int width, height;
};
// Projectors, a laptop and a screen, and upright a tablet and a phone (CSS pixels at 1×).
const Size kSizes[] = {{1024, 768},  {1280, 720}, {1366, 768}, {1600, 900},
                       {1920, 1080}, {768, 1024}, {390, 844}};

class ClassroomLayout : public test::BareImGui {};

TEST_F(ClassroomLayout, EveryPresetsSubjectFillsTheSceneViewportAndItsLabelsDoNotOverlap) {
  ImGui::NewFrame();  // for CalcTextSize
  for (const std::string& preset : presetNames()) {
    const AppState state = labs::stateFromJson(presetJson(preset), AppState{});
    const Lab& lab = registry().of(state.lab);
    for (const Size& size : kSizes) {
      for (const float unit : {1.0f, 1.5f, 2.0f}) {
        const FrameLayout layout = frameLayout(size.width, size.height, unit, true, false);
        const scene::Viewport& v = layout.scene;
        // The sidebar and the scene share the width, or upright the height; neither covers
        // the other.
        if (layout.sheet) {
          EXPECT_EQ(v.y + v.height + layout.sheetHandle, layout.sidebarPosition.y) << preset;
        } else {
          EXPECT_EQ(v.x, static_cast<int>(layout.sidebarSize.x)) << preset;
          EXPECT_EQ(v.x + v.width, size.width) << preset;
        }
        const scene::Scene scene = lab.view(state)->scene(lab.cameraFor(state, v.aspect()));
        const std::string where = preset + " at " + std::to_string(size.width) + "x" +
                                  std::to_string(size.height) + ", unit " + std::to_string(unit);
        // The subject is wholly in view and fills it: its box on the screen reaches across
        // 45 % or more of the viewport's height or width, whichever its shape fills first.
        Eigen::AlignedBox2f onScreen;
        std::vector<Eigen::Vector3f> subject;
        for (const scene::MeshInstance& m : scene.meshes) {
          if (!m.subject) continue;
          for (const scene::Vertex& vertex : m.mesh->vertices) {
            subject.push_back((m.model * vertex.position.homogeneous()).head<3>());
          }
        }
        for (const scene::LineBatch& batch : scene.lines) {
          if (!batch.subject) continue;
          for (const scene::LineVertex& vertex : batch.vertices) subject.push_back(vertex.position);
        }
        for (const Eigen::Vector3f& world : subject) {
          Eigen::Vector2f pixel;
          ASSERT_TRUE(render::projectToPixel(scene.camera, world, v.width, v.height, pixel))
              << where;
          // A pixel of slack for the rounding of the last vertex on an edge.
          ASSERT_TRUE(pixel.x() >= -1 && pixel.y() >= -1 && pixel.x() <= v.width + 1 &&
                      pixel.y() <= v.height + 1)
              << where << ": a point of the subject at " << pixel.transpose();
          onScreen.extend(pixel);
        }
        ASSERT_FALSE(onScreen.isEmpty()) << where << ": no subject";
        const float fills = std::max(onScreen.sizes().x() / static_cast<float>(v.width),
                                     onScreen.sizes().y() / static_cast<float>(v.height));
        EXPECT_GE(fills, 0.45f) << where;
        std::vector<Eigen::Vector2f> sizes;
        for (const scene::Label& label : scene.labels) {
          const ImVec2 text = ImGui::CalcTextSize(label.text.c_str());
          sizes.emplace_back(unit * text.x, unit * text.y);
        }
        const std::vector<render::PlacedLabel> placed = render::placeLabels(scene, v, sizes);
        // At the window's own font scale on a landscape screen, every label that must show
        // finds a place (only sky-grid values may be left out).
        if (unit == 1.0f && !layout.sheet) {
          for (std::size_t i = 0; i < scene.labels.size(); ++i) {
            const bool shown =
                std::any_of(placed.begin(), placed.end(),
                            [&](const render::PlacedLabel& p) { return p.index == i; });
            EXPECT_TRUE(shown || scene.labels[i].optional) << where << ": " << scene.labels[i].text;
          }
        }
        for (std::size_t i = 0; i < placed.size(); ++i) {
          const Eigen::Vector2f end = placed[i].topLeft + placed[i].size;
          EXPECT_TRUE(placed[i].topLeft.x() >= v.x && placed[i].topLeft.y() >= v.y &&
                      end.x() <= v.x + v.width && end.y() <= v.y + v.height)
              << where << ": " << scene.labels[placed[i].index].text;
          for (std::size_t j = i + 1; j < placed.size(); ++j) {
            EXPECT_FALSE(render::overlap(placed[i], placed[j]))
                << where << ": " << scene.labels[placed[i].index].text << " / "
                << scene.labels[placed[j].index].text;
          }
        }
      }
    }
  }
  ImGui::EndFrame();
}

// WCAG 2's own examples: black on white is 21:1, a colour on itself 1:1.
// A phone or a tablet held upright: the scene on top across the width, the panels below it
// as a sheet under its handle, the heights adding up; the sheet's share stays within its
// limits however far it is dragged.
TEST(PortraitLayout, TheSceneIsOnTopAndThePanelsASheetBelowIt) {
  for (const Size size : {Size{780, 1688}, Size{1024, 1366}, Size{720, 721}}) {
    for (const float share : {0.45f, 0.3f, 0.05f, 0.99f}) {
      const FrameLayout layout = frameLayout(size.width, size.height, 2.0f, true, false, share);
      const std::string where = std::to_string(size.width) + "x" + std::to_string(size.height) +
                                " at " + std::to_string(share);
      ASSERT_TRUE(layout.sheet) << where;
      EXPECT_EQ(layout.scene.x, 0) << where;
      EXPECT_EQ(layout.scene.y, 0) << where;
      EXPECT_EQ(layout.scene.width, size.width) << where;
      EXPECT_EQ(layout.sidebarPosition.x, 0.0f) << where;
      EXPECT_EQ(layout.sidebarSize.x, static_cast<float>(size.width)) << where;
      EXPECT_EQ(layout.sheetHandle, 48.0f) << where;  // 24 units, for a finger
      EXPECT_EQ(layout.sidebarPosition.y,
                static_cast<float>(layout.scene.height) + layout.sheetHandle)
          << where;
      EXPECT_EQ(layout.sidebarPosition.y + layout.sidebarSize.y, static_cast<float>(size.height))
          << where;
      const float sheetShare =
          (layout.sidebarSize.y + layout.sheetHandle) / static_cast<float>(size.height);
      EXPECT_NEAR(sheetShare, std::clamp(share, kMinSheetShare, kMaxSheetShare), 1e-3f) << where;
    }
  }
  // Square or wider: the sidebar beside the scene, as on every landscape screen.
  EXPECT_FALSE(frameLayout(800, 800, 1.0f, true, false).sheet);
  EXPECT_FALSE(frameLayout(780, 1688, 1.0f, false, false).sheet);  // no panels: all scene
}

TEST(HighContrast, ContrastRatioFollowsWcag) {
  EXPECT_NEAR(scene::contrastRatio({0, 0, 0}, {1, 1, 1}), 21.0, 1e-9);
  EXPECT_NEAR(scene::contrastRatio({0.5f, 0.2f, 0.9f}, {0.5f, 0.2f, 0.9f}), 1.0, 1e-9);
  // #777777 on white is the classic near-miss, 4.48:1.
  EXPECT_NEAR(scene::contrastRatio(Eigen::Vector3f::Constant(0x77 / 255.0f), {1, 1, 1}), 4.48,
              0.01);
}

TEST(HighContrast, EveryPresetsLabelsReadAtFourAndAHalfToOneAndItsLinesAtThreeToOne) {
  for (const std::string& preset : presetNames()) {
    const AppState state = labs::stateFromJson(presetJson(preset), AppState{});
    const Lab& lab = registry().of(state.lab);
    scene::Scene scene = lab.view(state)->scene(lab.cameraFor(state, 16.0f / 9));
    scene::applyHighContrast(scene);
    for (const scene::Label& label : scene.labels) {
      EXPECT_GE(scene::contrastRatio(label.color.head<3>(), scene::kLabelBox), 4.5)
          << preset << ": " << label.text;
    }
    // Lines against the darker and the lighter end of the sky.
    for (const scene::LineBatch& batch : scene.lines) {
      for (const scene::LineVertex& v : batch.vertices) {
        for (const Eigen::Vector3f& sky :
             {scene.environment.skyZenith, scene.environment.skyHorizon}) {
          ASSERT_GE(scene::contrastRatio(v.color.head<3>(), sky), 3.0)
              << preset << ": " << batch.tag;
        }
        ASSERT_EQ(v.color.w(), 1.0f) << preset << ": " << batch.tag;
      }
    }
  }
}

}  // namespace
}  // namespace gimbal::labs
