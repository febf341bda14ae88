#include "render/overlay.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <filesystem>
#include <fstream>

#include "render/camera.hpp"
#include "render/gl.hpp"
#include "render/label_layout.hpp"
#include "scene/draw.hpp"
#include "scene/high_contrast.hpp"

namespace gimbal::render {

namespace {

// Symbols the panels use beyond basic Latin; the whole Greek block is included so panel
// code may use any letter. U+0307 is the combining dot of α̇ (a rate), drawn over the
// letter before it; ′ ″ ‴ name the step-through's moved axes (x′, y″), ⁻ with ¹ an inverse.
constexpr const char* kExtraGlyphs = u8"°±−×·²³√≈≤≥⊗←→↑↓ᵀ‖∞₀⁻̇′″‴";
// Beyond ImGui's default Latin-1: Latin Extended-A (Polish, Czech, Turkish, ... in a teacher's
// lesson file) and Greek.
const ImWchar kMoreLetters[] = {0x0100, 0x017F, 0x0386, 0x03CE, 0};

constexpr const char* kSystemFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The font named by the options, or the first of fontSearchPath() that can be read; empty
// with `error` naming every file tried.
std::string findFont(const OverlayOptions& options, std::string& error) {
  const std::vector<std::string> candidates =
      options.fontPath.empty() ? fontSearchPath() : std::vector<std::string>{options.fontPath};
  std::string tried;
  for (const std::string& path : candidates) {
    if (std::ifstream(path)) return path;
    tried += (tried.empty() ? "" : ", ") + path;
  }
  error = "no font file: tried " + tried + " (Debian package fonts-dejavu-core provides " +
          kSystemFont + ")";
  return {};
}

ImU32 toImColor(const Eigen::Vector4f& color) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(color.x(), color.y(), color.z(), color.w()));
}

}  // namespace

std::vector<std::string> fontSearchPath() {
  std::vector<std::string> paths;
  // The running executable's own path (none in the browser, whose font is preloaded at
  // the system path).
  std::error_code noExecutable;
  const std::filesystem::path executable =
      std::filesystem::read_symlink("/proc/self/exe", noExecutable);
  if (!noExecutable) {
    paths.push_back(
        (executable.parent_path().parent_path() / "share/gimbal-lab/fonts/DejaVuSans.ttf")
            .string());
  }
  paths.push_back(kSystemFont);
  return paths;
}

std::unique_ptr<Overlay> Overlay::create(const OverlayOptions& options, std::string& error) {
  const std::string fontPath = findFont(options, error);
  if (fontPath.empty()) return nullptr;
  std::unique_ptr<Overlay> overlay(new Overlay());
  overlay->context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(overlay->context_);  // CreateContext keeps an existing one current
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  io.UserData = overlay.get();
  ImGui::StyleColorsDark();

  ImFontGlyphRangesBuilder builder;
  builder.AddRanges(io.Fonts->GetGlyphRangesDefault());
  builder.AddRanges(kMoreLetters);
  builder.AddText(kExtraGlyphs);
  builder.BuildRanges(&overlay->glyphRanges_);
  ImFont* body = io.Fonts->AddFontFromFileTTF(fontPath.c_str(), options.fontPixels, nullptr,
                                              overlay->glyphRanges_.Data);
  overlay->bigFont_ = io.Fonts->AddFontFromFileTTF(fontPath.c_str(), options.bigFontPixels, nullptr,
                                                   overlay->glyphRanges_.Data);
  if (!body || !overlay->bigFont_ || !io.Fonts->Build()) {
    error = "ImGui could not load the font " + fontPath;
    return nullptr;
  }
  io.FontDefault = body;

  if (options.window) {
    overlay->glfwInput_ = ImGui_ImplGlfw_InitForOpenGL(options.window, true);
    if (!overlay->glfwInput_) {
      error = "ImGui's GLFW backend failed to initialise";
      return nullptr;
    }
  }
  overlay->rendererReady_ = ImGui_ImplOpenGL3_Init(kGlslVersion);
  if (!overlay->rendererReady_) {
    error = "ImGui's OpenGL3 backend failed to initialise";
    return nullptr;
  }
  return overlay;
}

Overlay::~Overlay() {
  ImGui::SetCurrentContext(context_);
  if (rendererReady_) ImGui_ImplOpenGL3_Shutdown();
  if (glfwInput_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(context_);
}

void Overlay::beginFrame(int width, int height) {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_NewFrame();
  if (glfwInput_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;  // fixed, so headless frames are reproducible
  }
  ImGui::NewFrame();
}

std::vector<PlacedLabel> Overlay::drawLabels(const scene::Scene& scene,
                                             const scene::Viewport& viewport, bool highContrast) {
  // Behind the panels, over the scene: a label never covers a control or a readout.
  ImDrawList* drawList = ImGui::GetBackgroundDrawList();
  drawList->PushClipRect(ImVec2(static_cast<float>(viewport.x), static_cast<float>(viewport.y)),
                         ImVec2(static_cast<float>(viewport.x + viewport.width),
                                static_cast<float>(viewport.y + viewport.height)));
  std::vector<Eigen::Vector2f> sizes;
  for (const scene::Label& label : scene.labels) {
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    sizes.emplace_back(size.x, size.y);
  }
  const float opacity = highContrast ? 1.0f : scene::kLabelBoxOpacity;
  const ImU32 box = toImColor(
      Eigen::Vector4f(scene::kLabelBox.x(), scene::kLabelBox.y(), scene::kLabelBox.z(), opacity));
  const std::vector<PlacedLabel> placed = placeLabels(scene, viewport, sizes);
  for (const PlacedLabel& p : placed) {
    const scene::Label& label = scene.labels[p.index];
    // Opaque, a ghost's label too: what a label says must read.
    const Eigen::Vector4f ink = scene::opaque(scene::labelInk(label.color.head<3>(), highContrast));
    const ImVec2 at(p.topLeft.x(), p.topLeft.y()), end(at.x + p.size.x(), at.y + p.size.y());
    if (p.away) {  // a leader from the point to the nearest point of the box
      const Eigen::Vector2f near = p.anchor.cwiseMax(p.topLeft).cwiseMin(p.topLeft + p.size);
      drawList->AddLine(ImVec2(p.anchor.x(), p.anchor.y()), ImVec2(near.x(), near.y()),
                        toImColor(ink), 1.5f);
    }
    drawList->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(end.x + 2, end.y + 1), box, 3.0f);
    drawList->AddText(at, toImColor(ink), label.text.c_str());
  }
  drawList->PopClipRect();
  return placed;
}

void Overlay::endFrame(bool holdForeground) {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  ImDrawData* data = ImGui::GetDrawData();
  foreground_ = ImDrawData();
  ImDrawList* list = ImGui::GetForegroundDrawList();
  // ImGui appends the foreground list last, and only when it holds something.
  if (!holdForeground || data->CmdListsCount == 0 ||
      data->CmdLists[data->CmdListsCount - 1] != list) {
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  ImDrawData rest = *data;
  rest.CmdListsCount -= 1;
  rest.TotalVtxCount -= list->VtxBuffer.Size;
  rest.TotalIdxCount -= list->IdxBuffer.Size;
  ImGui_ImplOpenGL3_RenderDrawData(&rest);
  foreground_ = *data;
  foreground_.CmdLists += data->CmdListsCount - 1;
  foreground_.CmdListsCount = 1;
  foreground_.TotalVtxCount = list->VtxBuffer.Size;
  foreground_.TotalIdxCount = list->IdxBuffer.Size;
}

void Overlay::drawForeground() {
  ImGui::SetCurrentContext(context_);
  if (foreground_.Valid && foreground_.CmdListsCount > 0) {
    ImGui_ImplOpenGL3_RenderDrawData(&foreground_);
  }
}

void Overlay::discardFrame() {
  ImGui::SetCurrentContext(context_);
  ImGui::EndFrame();
}

void Overlay::settle(int width, int height, const std::function<void()>& panels) {
  constexpr int kSettlingFrames = 2;
  for (int i = 0; i < kSettlingFrames; ++i) {
    beginFrame(width, height);
    panels();
    discardFrame();
  }
}

ImFont* Overlay::bigFont() {
  if (!ImGui::GetCurrentContext()) return nullptr;
  const Overlay* overlay = static_cast<const Overlay*>(ImGui::GetIO().UserData);
  return overlay ? overlay->bigFont_ : nullptr;
}

}  // namespace gimbal::render
