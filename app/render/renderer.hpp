// Draws a scene::Scene with OpenGL 3.3 core: the sky and grid ground, the meshes (lit),
// then the line ribbons, depth-tested ones first and on-top ones last. Labels and panels
// are the Overlay's job. Needs a current, glad-loaded context (GlContext::activate) for
// its whole life. Colours are written as the scene gives them (no sRGB encoding), so the
// RGB a scene builder picks for an emissive mesh or a line is the RGB of the pixel.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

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
  //
  // A frame is drawn in stages: the sky and ground, then each mesh instance in order, the
  // opaque ones first and then the translucent ones (Material::opacity < 1). When
  // a frame begins with the same stages as the frame before (same camera, environment,
  // size, and the same leading meshes where they were), the target keeps a copy of the
  // samples after those stages, and later frames that begin the same way copy it back
  // instead of drawing them again: the same pixels in less time (a sweep of one joint, an
  // idle window).
  //
  // The scene fills `viewport` of the target; the rest is cleared (panels go there).
  void draw(const scene::Scene& scene, Framebuffer& target, const scene::Viewport& viewport);

  // Waits until the GL has done all it was asked (a frame timed includes its rendering).
  static void finish();
  // The GL's renderer string: "llvmpipe (LLVM 15.0.6, 256 bits)".
  static std::string glRenderer();

 private:
  struct GpuMesh {
    std::weak_ptr<const scene::Mesh> owner;  // expired → the address may be reused
    unsigned vao = 0, vbo = 0, ebo = 0;
    int indexCount = 0;
    std::uint64_t upload = 0;  // which upload filled the buffers, for stage tags
  };

  // Everything the sky and ground pass depends on besides the target's size: its uniforms.
  struct Background {
    Eigen::Matrix4f rayFromNdc, viewProj;
    Eigen::Vector3f eye, skyZenith, skyHorizon, ground;
    bool drawGround = true;
  };

  Renderer() = default;
  const GpuMesh& upload(const std::shared_ptr<const scene::Mesh>& mesh);
  void releaseExpiredMeshes();
  // The frame's stages as the bits of everything each is drawn from, one after another:
  // stage 0 is the background with the mesh program's per-frame uniforms, stage i + 1 the
  // mesh instance order[i] (uploaded here if new). Stage s ends at stageEnd[s]. Frames whose
  // tags agree up to the end of a stage have the same samples after it.
  std::vector<std::uint32_t> stageTags(const scene::Scene& scene,
                                       const std::vector<std::size_t>& order,
                                       const Background& background, const Eigen::Vector3f& light,
                                       const scene::Viewport& viewport,
                                       std::vector<std::size_t>& stageEnd);
  void drawBackground(const Background& background);
  // Sets the mesh program's per-frame uniforms; drawMesh then draws one instance.
  void beginMeshes(const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& light,
                   const Eigen::Vector3f& eye);
  void drawMesh(const scene::MeshInstance& instance);
  void drawLines(const scene::Scene& scene, const Eigen::Matrix4f& viewProj,
                 const scene::Viewport& viewport);
  // glViewport for `viewport`, whose y counts down from the top of `target`.
  static void useViewport(const Framebuffer& target, const scene::Viewport& viewport);

  GlProgram background_, mesh_, line_;
  unsigned emptyVao_ = 0;  // core profile needs a bound VAO even for attribute-less draws
  unsigned lineVao_ = 0, lineVbo_ = 0;
  std::unordered_map<const scene::Mesh*, GpuMesh> meshes_;
  std::uint64_t uploads_ = 0;
  std::vector<std::uint32_t> previousFrame_;  // the last frame's stage tags, one after another
};

}  // namespace gimbal::render
