#include "labs/camera_presets.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/euler.hpp"

namespace gimbal::labs {

namespace {

scene::Camera sideCamera(const scene::Camera& base, const Eigen::Vector3f& centre, float distance) {
  scene::Camera c = base;
  c.target = centre;
  c.eye = centre + Eigen::Vector3f(0.0f, -distance, 0.12f * distance);
  c.up = Eigen::Vector3f::UnitZ();
  return c;
}

scene::Camera topCamera(const scene::Camera& base, const Eigen::Vector3f& centre, float distance) {
  scene::Camera c = base;
  c.target = centre;
  c.eye = centre + Eigen::Vector3f(0.0f, 0.0f, distance);
  c.up = Eigen::Vector3f::UnitX();
  return c;
}

}  // namespace

std::vector<CameraPreset> autoSideTopPresets() {
  return {{CameraView::Auto, "auto", false},
          {CameraView::Side, "side", false},
          {CameraView::Top, "top", false}};
}

scene::Camera autoSideTopCamera(CameraView view, const scene::Camera& base,
                                const Eigen::Vector3f& centre, float distance) {
  switch (view) {
    case CameraView::Auto:
    case CameraView::CloseUp:
      return base;
    case CameraView::Side:
      return sideCamera(base, centre, distance);
    case CameraView::Top:
      return topCamera(base, centre, distance);
  }
  return base;
}

bool followsState(const Lab& lab, CameraView view) {
  for (const CameraPreset& preset : lab.cameraPresets()) {
    if (preset.view == view) return preset.followsState;
  }
  return false;
}

}  // namespace gimbal::labs
