#include "frame/frame_composer.hpp"

#include <memory>

#include "scene/high_contrast.hpp"
#include "ui/widgets.hpp"

namespace gimbal::frame {

labs::FrameLayout composeFrame(AppState& state, const labs::Labs& labs, const FrameSpec& spec,
                               const FrameHooks& hooks, render::Renderer& renderer,
                               render::Overlay& overlay, render::Framebuffer& target) {
  const auto layoutNow = [&] {
    return labs::frameLayout(spec.width, spec.height, spec.uiUnit.value_or(ui::uiUnit()),
                             state.showPanels, spec.sidebarRight, spec.sheetShare);
  };
  // The panels run first, so the scene drawn below already shows what they changed. The
  // lab's view is derived once, unless the panels change the state.
  std::unique_ptr<labs::LabView> view = labs.of(state.lab).view(state);
  if (spec.settle) {
    overlay.settle(spec.width, spec.height, [&] { hooks.panels(layoutNow(), state, *view); });
  }
  overlay.beginFrame(spec.width, spec.height);
  const labs::FrameLayout layout = layoutNow();
  if (hooks.panels(layout, state, *view)) view = labs.of(state.lab).view(state);

  const FrameHooks::Target drawn = hooks.target ? hooks.target() : FrameHooks::Target{&target};
  if (!drawn.scene) {
    drawn.framebuffer->clear();
  } else {
    const labs::Lab& lab = labs.of(state.lab);
    scene::Scene scene = view->scene(lab.cameraFor(state, layout.scene.aspect()));
    if (spec.highContrast) scene::applyHighContrast(scene);
    renderer.draw(scene, *drawn.framebuffer, layout.scene);
    overlay.drawLabels(scene, layout.scene, spec.highContrast);
  }
  drawn.framebuffer->bindSingleSampled();
  overlay.endFrame(spec.holdForeground);
  return layout;
}

}  // namespace gimbal::frame
