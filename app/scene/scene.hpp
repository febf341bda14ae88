// What the renderer draws: plain data, built from the core's state by the scene builders.
// Data flows one way: AppState → core model → Scene → Renderer → Framebuffer. Nothing
// here knows the state or the labs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "scene/camera.hpp"

namespace gimbal::scene {

struct Vertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
  Eigen::Vector3f color;  // display RGB in [0, 1], written as given (no sRGB step)
};

// An indexed triangle mesh in its own model space. Built once and shared: the renderer
// uploads each distinct Mesh object once and keys its GPU buffers by address.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise front faces
};

struct Material {
  float specular = 0.3f;    // strength of the Blinn–Phong highlight
  float shininess = 32.0f;  // its exponent
  float emissive = 0.0f;    // 1 = unlit (highlights, markers)
  // Below 1 the mesh is a see-through ghost: the renderer draws it after every opaque mesh,
  // blended, its back faces culled and without writing depth, so what lies behind shows.
  float opacity = 1.0f;
};

struct MeshInstance {
  std::shared_ptr<const Mesh> mesh;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // model → world
  Material material;
  bool subject = false;  // part of what the lab is about, which its automatic camera frames
};

struct LineVertex {
  Eigen::Vector3f position;  // world
  Eigen::Vector4f color;     // RGBA
};

// Polylines drawn as screen-space ribbons `widthPx` wide (GL core has no wide lines).
// Consecutive vertex pairs form segments (GL_LINES order).
struct LineBatch {
  std::vector<LineVertex> vertices;
  float widthPx = 2.0f;
  bool depthTested = true;  // false: drawn on top of the meshes (axes, line of sight)
  std::string tag;          // what the batch shows ("line-of-sight", ...), for tests and tools
  bool subject = false;     // part of what the lab is about (a path it traces), as a mesh's
};

// A text label anchored at a world point; the overlay draws it where it projects.
struct Label {
  Eigen::Vector3f position;
  std::string text;
  Eigen::Vector4f color{1, 1, 1, 1};
  bool optional = false;  // left out where it would crowd the others (a grid value)
};

struct Environment {
  Eigen::Vector3f lightDirection{-0.4f, -0.3f, -0.85f};  // direction the light travels
  Eigen::Vector3f skyZenith{0.20f, 0.42f, 0.78f};
  Eigen::Vector3f skyHorizon{0.78f, 0.86f, 0.95f};
  Eigen::Vector3f ground{0.42f, 0.55f, 0.33f};
  bool drawGround = true;  // ground plane with a grid, out to the horizon
};

struct Scene {
  Camera camera;
  Environment environment;
  std::vector<MeshInstance> meshes;
  std::vector<LineBatch> lines;
  std::vector<Label> labels;
};

}  // namespace gimbal::scene
