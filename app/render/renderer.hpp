// Draws a scene::Scene with OpenGL 3.3 core: the sky and grid ground, the meshes (lit),
// then the line ribbons, depth-tested ones first and on-top ones last. Labels and panels
// are the Overlay's job. Needs a current, glad-loaded context (GlContext::activate) for
// its whole life. Colours are written as the scene gives them (no sRGB encoding), so the
// RGB a scene builder picks for an emissive mesh or a line is the RGB of the pixel.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include "render/framebuffer.hpp"
#include "render/gl_program.hpp"
#include "scene/scene.hpp"

namespace gimbal::render {

class Renderer {
 public:
  // Compiles the embedded shaders. Null with the compile log in `error` on failure.
  static std::unique_ptr<Renderer> create(std::string& error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears `target` and draws `scene` into it; the target stays bound afterwards, so the
  // overlay can draw on top. Meshes are uploaded the first time each Mesh object is seen
  // and kept while the scene still owns it.
  void draw(const scene::Scene& scene, const Framebuffer& target);

 private:
  struct GpuMesh {
    std::weak_ptr<const scene::Mesh> owner;  // expired → the address may be reused
    unsigned vao = 0, vbo = 0, ebo = 0;
    int indexCount = 0;
  };

  Renderer() = default;
  const GpuMesh& upload(const std::shared_ptr<const scene::Mesh>& mesh);
  void releaseExpiredMeshes();
  void drawBackground(const scene::Scene& scene, const Eigen::Matrix4f& view,
                      const Eigen::Matrix4f& projection);
  void drawMeshes(const scene::Scene& scene, const Eigen::Matrix4f& viewProj);
  void drawLines(const scene::Scene& scene, const Eigen::Matrix4f& viewProj,
                 const Framebuffer& target);

  GlProgram background_, mesh_, line_;
  unsigned emptyVao_ = 0;  // core profile needs a bound VAO even for attribute-less draws
  unsigned lineVao_ = 0, lineVbo_ = 0;
  std::unordered_map<const scene::Mesh*, GpuMesh> meshes_;
};

}  // namespace gimbal::render
