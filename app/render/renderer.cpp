#include "render/renderer.hpp"

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <vector>

#include "render/camera.hpp"
#include "shaders.hpp"

namespace gimbal::render {

namespace {

constexpr float kAmbient = 0.35f;
constexpr float kGridSpacing = 1.0f;          // metres
constexpr float kGroundFadeDistance = 60.0f;  // metres

void setMatrix(int location, const Eigen::Matrix4f& matrix) {
  glUniformMatrix4fv(location, 1, GL_FALSE, matrix.data());  // Eigen is column-major, as GL
}

void setVector(int location, const Eigen::Vector3f& vector) {
  glUniform3f(location, vector.x(), vector.y(), vector.z());
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(std::string& error) {
  std::unique_ptr<Renderer> renderer(new Renderer());
  if (!renderer->background_.build("background", shaders::background_vert, nullptr,
                                   shaders::background_frag, error) ||
      !renderer->mesh_.build("mesh", shaders::mesh_vert, nullptr, shaders::mesh_frag, error) ||
      !renderer->line_.build("line", shaders::line_vert, shaders::line_geom, shaders::line_frag,
                             error)) {
    return nullptr;
  }
  glGenVertexArrays(1, &renderer->emptyVao_);
  glGenVertexArrays(1, &renderer->lineVao_);
  glGenBuffers(1, &renderer->lineVbo_);
  glBindVertexArray(renderer->lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, renderer->lineVbo_);
  constexpr GLsizei stride = 7 * sizeof(float);  // position xyz, colour rgba
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(3 * sizeof(float)));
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

void Renderer::draw(const scene::Scene& scene, const Framebuffer& target) {
  releaseExpiredMeshes();
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);

  const float aspect = static_cast<float>(target.width()) / static_cast<float>(target.height());
  const Eigen::Matrix4f view = viewMatrix(scene.camera);
  const Eigen::Matrix4f projection = projectionMatrix(scene.camera, aspect);
  const Eigen::Matrix4f viewProj = projection * view;

  drawBackground(scene, view, projection);
  drawMeshes(scene, viewProj);
  drawLines(scene, viewProj, target);
  glBindVertexArray(0);
  glUseProgram(0);
}

void Renderer::drawBackground(const scene::Scene& scene, const Eigen::Matrix4f& view,
                              const Eigen::Matrix4f& projection) {
  // Rays from the rotation part only: without the eye translation the inverse stays well
  // conditioned, and it maps NDC straight to world directions.
  Eigen::Matrix4f rotation = view;
  rotation.block<3, 1>(0, 3).setZero();
  const Eigen::Matrix4f rayFromNdc = (projection * rotation).inverse();
  const scene::Environment& environment = scene.environment;

  glUseProgram(background_.id());
  setMatrix(background_.uniform("rayFromNdc"), rayFromNdc);
  setMatrix(background_.uniform("viewProj"), projection * view);
  setVector(background_.uniform("eye"), scene.camera.eye);
  setVector(background_.uniform("skyZenith"), environment.skyZenith);
  setVector(background_.uniform("skyHorizon"), environment.skyHorizon);
  setVector(background_.uniform("groundColor"), environment.ground);
  glUniform1i(background_.uniform("drawGround"), environment.drawGround ? 1 : 0);
  glUniform1f(background_.uniform("gridSpacing"), kGridSpacing);
  glUniform1f(background_.uniform("fadeDistance"), kGroundFadeDistance);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);  // it is the first pass and writes the ground's own depth
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::drawMeshes(const scene::Scene& scene, const Eigen::Matrix4f& viewProj) {
  glUseProgram(mesh_.id());
  setMatrix(mesh_.uniform("viewProj"), viewProj);
  setVector(mesh_.uniform("lightDirection"), scene.environment.lightDirection.normalized());
  setVector(mesh_.uniform("eye"), scene.camera.eye);
  glUniform1f(mesh_.uniform("ambient"), kAmbient);
  const int model = mesh_.uniform("model");
  const int normalMatrix = mesh_.uniform("normalMatrix");
  const int specular = mesh_.uniform("specular");
  const int shininess = mesh_.uniform("shininess");
  const int emissive = mesh_.uniform("emissive");

  glDepthFunc(GL_LESS);
  for (const scene::MeshInstance& instance : scene.meshes) {
    if (!instance.mesh || instance.mesh->indices.empty()) continue;
    const GpuMesh& gpu = upload(instance.mesh);
    const Eigen::Matrix3f linear = instance.model.topLeftCorner<3, 3>();
    const Eigen::Matrix3f normals = linear.inverse().transpose();
    setMatrix(model, instance.model);
    glUniformMatrix3fv(normalMatrix, 1, GL_FALSE, normals.data());
    glUniform1f(specular, instance.material.specular);
    glUniform1f(shininess, instance.material.shininess);
    glUniform1f(emissive, instance.material.emissive);
    // A mirroring model matrix turns counter-clockwise faces clockwise on screen.
    glFrontFace(linear.determinant() < 0 ? GL_CW : GL_CCW);
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glFrontFace(GL_CCW);
}

void Renderer::drawLines(const scene::Scene& scene, const Eigen::Matrix4f& viewProj,
                         const Framebuffer& target) {
  glUseProgram(line_.id());
  setMatrix(line_.uniform("viewProj"), viewProj);
  glUniform2f(line_.uniform("viewportSize"), static_cast<float>(target.width()),
              static_cast<float>(target.height()));
  const int width = line_.uniform("widthPx");
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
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
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(batch.vertices.size() / 2 * 2));
    }
  }
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

}  // namespace gimbal::render
