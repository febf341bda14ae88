#include "render/renderer.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cstring>
#include <vector>

#include "render/camera.hpp"
#include "render/gl.hpp"
#include "shaders.hpp"

namespace gimbal::render {

namespace {

constexpr float kAmbient = 0.35f;
constexpr float kGridSpacing = 1.0f;          // metres
constexpr float kGroundFadeDistance = 60.0f;  // metres

void setMatrix(int location, const Eigen::Matrix4f& matrix) {
  glUniformMatrix4fv(location, 1, GL_FALSE, matrix.data());  // Eigen is column-major, as GL
}

// Appends `count` floats' bits to a frame's tags.
void appendFloats(std::vector<std::uint32_t>& tags, const float* values, int count) {
  const std::size_t at = tags.size();
  tags.resize(at + static_cast<std::size_t>(count));
  std::memcpy(&tags[at], values, static_cast<std::size_t>(count) * sizeof(float));
}

void setVector(int location, const Eigen::Vector3f& vector) {
  glUniform3f(location, vector.x(), vector.y(), vector.z());
}

// Source over destination, keeping the target's alpha at 1: translucent ribbons and meshes.
void enableBlending() {
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

bool translucent(const scene::MeshInstance& instance) { return instance.material.opacity < 1.0f; }

// The scene's mesh instances in the order they are drawn: the opaque ones, then the
// translucent ones, each in the scene's order. A translucent mesh writes no depth, so
// whatever is drawn after it would cover it.
std::vector<std::size_t> drawOrder(const scene::Scene& scene) {
  std::vector<std::size_t> order;
  for (bool second : {false, true}) {
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      if (translucent(scene.meshes[i]) == second) order.push_back(i);
    }
  }
  return order;
}

// The lines' tags: each batch's vertices and how it is drawn.
void appendLineTags(const scene::Scene& scene, std::vector<std::uint32_t>& tags) {
  for (const scene::LineBatch& batch : scene.lines) {
    tags.push_back(static_cast<std::uint32_t>(batch.vertices.size()));
    tags.push_back(batch.depthTested ? 1 : 0);
    appendFloats(tags, &batch.widthPx, 1);
    for (const scene::LineVertex& v : batch.vertices) {
      appendFloats(tags, v.position.data(), 3);
      appendFloats(tags, v.color.data(), 4);
    }
  }
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(std::string& error) {
  std::unique_ptr<Renderer> renderer(new Renderer());
  if (!renderer->background_.build("background", shaders::background_vert, shaders::background_frag,
                                   error) ||
      !renderer->mesh_.build("mesh", shaders::mesh_vert, shaders::mesh_frag, error) ||
      !renderer->line_.build("line", shaders::line_vert, shaders::line_frag, error)) {
    return nullptr;
  }
  glGenVertexArrays(1, &renderer->emptyVao_);
  glGenVertexArrays(1, &renderer->lineVao_);
  glGenBuffers(1, &renderer->lineVbo_);
  glBindVertexArray(renderer->lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, renderer->lineVbo_);
  // One instance per segment (line.vert): its start and end vertices, each position xyz
  // and colour rgba, are attributes 0–1 and 2–3.
  constexpr int kVertexFloats = 7;
  constexpr GLsizei stride = 2 * kVertexFloats * sizeof(float);
  for (GLuint end = 0; end < 2; ++end) {
    const std::size_t vertex = end * kVertexFloats * sizeof(float);
    glEnableVertexAttribArray(2 * end);
    glVertexAttribPointer(2 * end, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(vertex));
    glEnableVertexAttribArray(2 * end + 1);
    glVertexAttribPointer(2 * end + 1, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(vertex + 3 * sizeof(float)));
    glVertexAttribDivisor(2 * end, 1);
    glVertexAttribDivisor(2 * end + 1, 1);
  }
  glBindVertexArray(0);
  return renderer;
}

Renderer::~Renderer() {
  for (auto& entry : meshes_) {
    glDeleteVertexArrays(1, &entry.second.vao);
    glDeleteBuffers(1, &entry.second.vbo);
    glDeleteBuffers(1, &entry.second.ebo);
  }
  glDeleteVertexArrays(1, &emptyVao_);
  glDeleteVertexArrays(1, &lineVao_);
  glDeleteBuffers(1, &lineVbo_);
}

const Renderer::GpuMesh& Renderer::upload(const std::shared_ptr<const scene::Mesh>& mesh) {
  GpuMesh& gpu = meshes_[mesh.get()];
  if (gpu.vao != 0 && !gpu.owner.expired()) return gpu;
  // Interleaved floats rather than the Vertex struct itself: Eigen decides that layout.
  std::vector<float> data;
  data.reserve(mesh->vertices.size() * 9);
  for (const scene::Vertex& v : mesh->vertices) {
    data.insert(data.end(), v.position.data(), v.position.data() + 3);
    data.insert(data.end(), v.normal.data(), v.normal.data() + 3);
    data.insert(data.end(), v.color.data(), v.color.data() + 3);
  }
  if (gpu.vao == 0) {
    glGenVertexArrays(1, &gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glGenBuffers(1, &gpu.ebo);
  }
  glBindVertexArray(gpu.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
               mesh->indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei stride = 9 * sizeof(float);
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(attribute * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
  gpu.owner = mesh;
  gpu.indexCount = static_cast<int>(mesh->indices.size());
  gpu.upload = ++uploads_;
  return gpu;
}

void Renderer::releaseExpiredMeshes() {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (it->second.owner.expired()) {
      glDeleteVertexArrays(1, &it->second.vao);
      glDeleteBuffers(1, &it->second.vbo);
      glDeleteBuffers(1, &it->second.ebo);
      it = meshes_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<std::uint32_t> Renderer::stageTags(const scene::Scene& scene,
                                               const std::vector<std::size_t>& order,
                                               const Background& background,
                                               const Eigen::Vector3f& light,
                                               const scene::Viewport& viewport,
                                               std::vector<std::size_t>& stageEnd) {
  std::vector<std::uint32_t> tags;
  const auto append = [&tags](const float* values, int count) {
    appendFloats(tags, values, count);
  };
  append(background.rayFromNdc.data(), 16);
  append(background.viewProj.data(), 16);
  for (const Eigen::Vector3f* vector : {&background.eye, &background.skyZenith,
                                        &background.skyHorizon, &background.ground, &light}) {
    append(vector->data(), 3);
  }
  tags.push_back(background.drawGround ? 1 : 0);
  for (int v : {viewport.x, viewport.y, viewport.width, viewport.height}) {
    tags.push_back(static_cast<std::uint32_t>(v));
  }
  stageEnd.assign(1, tags.size());
  for (std::size_t index : order) {
    const scene::MeshInstance& instance = scene.meshes[index];
    const bool drawn = instance.mesh && !instance.mesh->indices.empty();
    const std::uint64_t uploadNumber = drawn ? upload(instance.mesh).upload : 0;
    tags.push_back(static_cast<std::uint32_t>(uploadNumber));
    tags.push_back(static_cast<std::uint32_t>(uploadNumber >> 32));
    append(instance.model.data(), 16);
    append(&instance.material.specular, 1);
    append(&instance.material.shininess, 1);
    append(&instance.material.emissive, 1);
    append(&instance.material.opacity, 1);
    stageEnd.push_back(tags.size());
  }
  return tags;
}

void Renderer::useViewport(const Framebuffer& target, const scene::Viewport& viewport) {
  glViewport(viewport.x, target.height() - viewport.y - viewport.height, viewport.width,
             viewport.height);
}

void Renderer::draw(const scene::Scene& scene, Framebuffer& target,
                    const scene::Viewport& viewport) {
  releaseExpiredMeshes();
  target.bind();
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  const float aspect = viewport.aspect();
  const Eigen::Matrix4f view = viewMatrix(scene.camera);
  const Eigen::Matrix4f projection = projectionMatrix(scene.camera, aspect);
  const Eigen::Matrix4f viewProj = projection * view;

  // Rays from the rotation part only: without the eye translation the inverse stays well
  // conditioned, and it maps NDC straight to world directions.
  Eigen::Matrix4f rotation = view;
  rotation.block<3, 1>(0, 3).setZero();
  const scene::Environment& environment = scene.environment;
  const Background background{(projection * rotation).inverse(),
                              viewProj,
                              scene.camera.eye,
                              environment.skyZenith,
                              environment.skyHorizon,
                              environment.ground,
                              environment.drawGround};

  const Eigen::Vector3f light = environment.lightDirection.normalized();
  const std::vector<std::size_t> order = drawOrder(scene);
  std::vector<std::size_t> stageEnd;
  std::vector<std::uint32_t> frame = stageTags(scene, order, background, light, viewport, stageEnd);
  const auto samePrefix = [&frame](const std::vector<std::uint32_t>& other, std::size_t end) {
    return other.size() >= end && std::equal(frame.begin(), frame.begin() + end, other.begin());
  };
  // The scene's every input, the lines' too: a frame that draws what the target kept draws
  // nothing.
  std::vector<std::uint32_t> whole = frame;
  appendLineTags(scene, whole);
  if (target.reuseScene(whole)) return;

  const int stages = static_cast<int>(stageEnd.size());
  int restored = -1;  // the last stage copied back from the target's saved samples
  for (int s = 0; s < stages; ++s) {
    if (stageEnd[s] == target.savedTag().size() && samePrefix(target.savedTag(), stageEnd[s])) {
      restored = s;
    }
  }
  // The stages this frame shares with the one before are likely to come again; keeping them
  // only then spares one-off frames the copy.
  int shared = -1;
  while (shared + 1 < stages && samePrefix(previousFrame_, stageEnd[shared + 1])) ++shared;
  const int save = shared > restored ? shared : -1;
  const auto saveAfter = [&](int stage) {
    if (stage == save) {
      target.saveSamples(
          std::vector<std::uint32_t>(frame.begin(), frame.begin() + stageEnd[stage]));
      useViewport(target, viewport);  // saving binds the whole target
    }
  };

  if (restored >= 0) {
    target.restoreSamples();
    useViewport(target, viewport);
  } else {
    target.clear(viewport);
    useViewport(target, viewport);
    drawBackground(background);
    saveAfter(0);
  }
  beginMeshes(viewProj, light, scene.camera.eye);
  for (int s = std::max(1, restored + 1); s < stages; ++s) {
    drawMesh(scene.meshes[order[static_cast<std::size_t>(s - 1)]]);
    saveAfter(s);
  }
  glFrontFace(GL_CCW);
  previousFrame_ = std::move(frame);

  drawLines(scene, viewProj, viewport);
  glBindVertexArray(0);
  glUseProgram(0);
  target.keepScene(std::move(whole));  // once it is all drawn: its resolve keeps it
}

void Renderer::drawBackground(const Background& background) {
  glUseProgram(background_.id());
  setMatrix(background_.uniform("rayFromNdc"), background.rayFromNdc);
  setMatrix(background_.uniform("viewProj"), background.viewProj);
  setVector(background_.uniform("eye"), background.eye);
  setVector(background_.uniform("skyZenith"), background.skyZenith);
  setVector(background_.uniform("skyHorizon"), background.skyHorizon);
  setVector(background_.uniform("groundColor"), background.ground);
  glUniform1i(background_.uniform("drawGround"), background.drawGround ? 1 : 0);
  glUniform1f(background_.uniform("gridSpacing"), kGridSpacing);
  glUniform1f(background_.uniform("fadeDistance"), kGroundFadeDistance);

  glDepthFunc(GL_ALWAYS);  // it is the first pass and writes the ground's own depth
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::beginMeshes(const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& light,
                           const Eigen::Vector3f& eye) {
  glUseProgram(mesh_.id());
  setMatrix(mesh_.uniform("viewProj"), viewProj);
  setVector(mesh_.uniform("lightDirection"), light);
  setVector(mesh_.uniform("eye"), eye);
  glUniform1f(mesh_.uniform("ambient"), kAmbient);
  glDepthFunc(GL_LESS);
}

void Renderer::drawMesh(const scene::MeshInstance& instance) {
  if (!instance.mesh || instance.mesh->indices.empty()) return;
  const GpuMesh& gpu = upload(instance.mesh);
  const Eigen::Matrix3f linear = instance.model.topLeftCorner<3, 3>();
  const Eigen::Matrix3f normals = linear.inverse().transpose();
  setMatrix(mesh_.uniform("model"), instance.model);
  glUniformMatrix3fv(mesh_.uniform("normalMatrix"), 1, GL_FALSE, normals.data());
  glUniform1f(mesh_.uniform("specular"), instance.material.specular);
  glUniform1f(mesh_.uniform("shininess"), instance.material.shininess);
  glUniform1f(mesh_.uniform("emissive"), instance.material.emissive);
  glUniform1f(mesh_.uniform("opacity"), instance.material.opacity);
  // A mirroring model matrix turns counter-clockwise faces clockwise on screen.
  glFrontFace(linear.determinant() < 0 ? GL_CW : GL_CCW);
  glBindVertexArray(gpu.vao);
  if (!translucent(instance)) {
    glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
    return;
  }
  // Only the front faces, blended as the line ribbons are; without writing depth, so that a
  // ghost does not hide what lies behind it. Pushed back by a depth step: a ghost face in
  // the plane of an opaque one (the desired attitude on the spacecraft when they differ only
  // about z, or slerp's body on the Euler path's where they agree) is then hidden behind
  // it, not drawn in stripes that depend on the rasterizer's rounding.
  enableBlending();
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
}

void Renderer::drawLines(const scene::Scene& scene, const Eigen::Matrix4f& viewProj,
                         const scene::Viewport& viewport) {
  glUseProgram(line_.id());
  setMatrix(line_.uniform("viewProj"), viewProj);
  glUniform2f(line_.uniform("viewportSize"), static_cast<float>(viewport.width),
              static_cast<float>(viewport.height));
  const int width = line_.uniform("widthPx");
  enableBlending();
  glDepthMask(GL_FALSE);  // translucent ribbons must not hide what is drawn after them
  glDepthFunc(GL_LEQUAL);
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  std::vector<float> data;
  // Depth-tested batches first, then the ones drawn on top of everything.
  for (bool depthTested : {true, false}) {
    if (depthTested) {
      glEnable(GL_DEPTH_TEST);
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    for (const scene::LineBatch& batch : scene.lines) {
      if (batch.depthTested != depthTested || batch.vertices.size() < 2) continue;
      data.clear();
      for (const scene::LineVertex& v : batch.vertices) {
        data.insert(data.end(), v.position.data(), v.position.data() + 3);
        data.insert(data.end(), v.color.data(), v.color.data() + 4);
      }
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                   data.data(), GL_STREAM_DRAW);
      glUniform1f(width, batch.widthPx);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4,
                            static_cast<GLsizei>(batch.vertices.size() / 2));
    }
  }
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

void Renderer::finish() {
#ifdef __EMSCRIPTEN__
  // Chromium's WebGL finish() is only a flush; reading a pixel back waits for the drawing.
  GLubyte pixel[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
#else
  glFinish();
#endif
}

std::string Renderer::glRenderer() {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

}  // namespace gimbal::render
