// `gimbal-lab snapshot`: renders a preset or state headlessly to PNG, or a sweep of PNGs or
// an animated GIF.
// UI state → core model → scene → renderer → framebuffer → PNG, the window's path minus
// the window.
#include "cli/snapshot.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "cli/errors.hpp"
#include "cli/image_size.hpp"
#include "cli/numbers.hpp"
#include "cli/output.hpp"
#include "files/atomic_file.hpp"
#include "frame/frame_composer.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "render/gif.hpp"
#include "render/headless_renderer.hpp"
#include "rotation_input/rotation_input.hpp"
#include "state/presets.hpp"
#include "text/printable.hpp"
#include "ui/theme.hpp"

namespace gimbal::cli {
namespace {

constexpr int kMaxSweepFrames = 10000;
// A GIF's frames are all kept until its palette is known: at most this many pixels in all
// (600 MB of RGBA), e.g. 160 frames at 1280×720 or 650 at 640×360.
constexpr double kMaxGifPixels = 150e6;

struct SnapshotOptions {
  std::optional<std::string> preset;
  std::optional<std::string> stateFile;
  std::string scene;
  std::optional<double> azimuth;
  std::optional<double> elevation;
  std::vector<std::string> euler;  // SEQ A B C
  int width = 1280;
  int height = 720;
  bool noUi = false;
  bool highContrast = false;
  std::optional<float> scale;
  std::string backend = "auto";
  std::string output;
  std::string sweep;
  bool bounce = false;
  std::optional<int> fps;
  bool loop = false;
  bool once = false;
  bool listPresets = false;
};

bool isGif(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gif";
}

// PARAM:FROM:TO:STEP, e.g. elevation:0:90:1. FROM and TO are both rendered.
struct Sweep {
  std::string parameter;
  std::vector<double> values;
};

const labs::Parameter* parameterOf(const labs::Lab& lab, const std::string& name) {
  for (const labs::Parameter& p : lab.parameters()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

// A parameter by its name ("elevation", "time"): the state's own lab's first, since labs
// may share a name ("time"), else the first lab's that has it; null if none has.
double* sweptField(AppState& s, const std::string& parameter) {
  const labs::Labs& labs = labs::registry();
  const labs::Parameter* p = parameterOf(labs.of(s.lab), parameter);
  for (auto lab = labs.all().begin(); !p && lab != labs.all().end(); ++lab) {
    p = parameterOf(**lab, parameter);
  }
  return p ? &p->field(s) : nullptr;
}

// "azimuth, elevation, ...": each name once.
std::string sweepParameterNames() {
  std::vector<std::string> names;
  for (const auto& lab : labs::registry().all()) {
    for (const labs::Parameter& p : lab->parameters()) {
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
    }
  }
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

Sweep parseSweep(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  AppState probe;
  if (parts.size() != 4 || !sweptField(probe, parts[0])) {
    throw UsageError("--sweep takes PARAM:FROM:TO:STEP with PARAM one of " + sweepParameterNames() +
                     "; got " + quoteValue(text));
  }
  const double from = parseFiniteNumber(parts[1]);
  const double to = parseFiniteNumber(parts[2]);
  const double step = parseFiniteNumber(parts[3]);
  if (step == 0.0 || (to > from && step < 0.0) || (to < from && step > 0.0)) {
    throw UsageError("--sweep step " + quoteValue(parts[3]) + " does not lead from " +
                     quoteValue(parts[1]) + " to " + quoteValue(parts[2]));
  }
  // The number of steps, once: a small slack so that 0:90:0.1 includes 90 despite
  // rounding in (TO - FROM) / STEP. When the last frame is TO up to that slack, it is TO
  // exactly: FROM + i·STEP may overshoot it by an ulp (-89.8 + 1798·0.1 > 90).
  constexpr double kSlack = 1e-9;
  const double steps = (to - from) / step;
  const double count = std::floor(steps + kSlack) + 1.0;
  if (!(count <= kMaxSweepFrames)) {
    throw UsageError("--sweep would write " + formatNumber(count) + " frames; the limit is " +
                     std::to_string(kMaxSweepFrames));
  }
  const int last = static_cast<int>(count) - 1;
  const bool endsAtTo = steps - last <= kSlack;
  Sweep sweep{parts[0], {}};
  for (int i = 0; i <= last; ++i) {
    sweep.values.push_back(i == last && endsAtTo ? to : from + i * step);
  }
  return sweep;
}

AppState resolveState(const SnapshotOptions& opt) {
  AppState s;
  try {
    if (opt.preset) s = labs::stateFromJson(presetJson(*opt.preset), s);
    if (opt.stateFile) {
      if (opt.stateFile->empty()) throw UsageError("--state needs a file name");
      s = labs::loadStateFile(*opt.stateFile, s);
    }
    if (!opt.scene.empty()) s.lab = opt.scene;
    // The flags of one lab's values go through that lab: its parameters, as --sweep sets
    // them, or its section, as a state file sets it.
    const labs::Labs& labs = labs::registry();
    if (opt.azimuth) parameterOf(labs.of("gunner"), "azimuth")->field(s) = *opt.azimuth;
    if (opt.elevation) parameterOf(labs.of("gunner"), "elevation")->field(s) = *opt.elevation;
    if (!opt.euler.empty()) {
      const EulerSequence sequence = rotation_input::parseSequence(opt.euler[0]);
      const nlohmann::json angles = {parseFiniteNumber(opt.euler[1]),
                                     parseFiniteNumber(opt.euler[2]),
                                     parseFiniteNumber(opt.euler[3])};
      labs.of("gimbal").readSection({{"sequence", sequence.name()}, {"angles", angles}}, s);
    }
    if (opt.noUi) s.showPanels = false;
    labs::validateState(s);
  } catch (const StateError& e) {
    throw UsageError(e.what());
  } catch (const PresetError& e) {
    throw UsageError(e.what());
  } catch (const rotation_input::InputError& e) {
    throw UsageError(e.what());
  }
  return s;
}

void writeImage(const render::Image& image, const std::string& path) {
  std::string error;
  if (!render::writePng(image, path, error)) throw UsageError(error);
}

// Refuses an output writeImage would refuse (a device, a FIFO, a directory), before the
// frames are drawn.
void checkOutput(const std::string& path) {
  try {
    checkWritableTarget(path);
  } catch (const FileError& e) {
    throw UsageError(e.what());
  }
}

std::string framePath(const std::string& directory, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%04zu.png", index);
  return (std::filesystem::path(directory) / name).string();
}

// A GIF is written whole where -o says, so the folder it goes into must be there and
// writable before the frames are drawn.
void checkParentDirectory(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::filesystem::path dir = parent.empty() ? std::filesystem::path(".") : parent;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec) || ::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw UsageError("cannot write " + path + ": " + dir.string() +
                     " is not an existing, writable directory");
  }
}

class Snapshotter {
 public:
  // `scale`: the window's font scale (--scale, Ctrl +/−): the body font 20·scale px.
  Snapshotter(backends::Backend backend, bool highContrast, float scale = 1.0f)
      : highContrast_(highContrast), scale_(scale) {
    std::string error;
    render::OverlayOptions fonts;
    fonts.fontPixels *= scale;
    fonts.bigFontPixels *= scale;
    renderer_ = render::HeadlessRenderer::create(backend, error, fonts);
    if (!renderer_) throw RuntimeFailure(error);
  }

  // The window's frame of `state` (frame/frame_composer.hpp), at the window's side and the
  // font scale (1: the body font is 20 px).
  render::Image render(const AppState& state, int width, int height) {
    frame::FrameSpec spec;
    spec.width = width;
    spec.height = height;
    spec.uiUnit = scale_;
    spec.highContrast = highContrast_;
    spec.settle = true;
    frame::FrameHooks hooks;
    hooks.panels = [this](const labs::FrameLayout& layout, AppState& shown,
                          const labs::LabView& view) {
      if (!shown.showPanels) return false;
      if (highContrast_ || scale_ != 1.0f) ui::applyTheme(highContrast_, scale_);
      labs::drawPanels(layout, shown, view, render::Overlay::bigFont());
      return false;
    };
    AppState shown = state;
    std::string error;
    render::Image image = renderer_->renderFrame(
        width, height,
        [&](render::Renderer& renderer, render::Overlay& overlay, render::Framebuffer& target) {
          frame::composeFrame(shown, labs::registry(), spec, hooks, renderer, overlay, target);
        },
        error);
    if (image.width == 0) throw RuntimeFailure(error);
    return image;
  }

  const char* backendName() const { return renderer_->backendName(); }

 private:
  std::unique_ptr<render::HeadlessRenderer> renderer_;
  bool highContrast_;
  float scale_;
};

// The frames as one animated GIF at -o: rendered one after another, each taken into the
// palette as it comes, then encoded and written whole.
void writeGif(Snapshotter& snapshotter, const std::vector<AppState>& frames,
              const SnapshotOptions& opt) {
  render::GifEncoder encoder;
  for (const AppState& frame : frames)
    encoder.add(snapshotter.render(frame, opt.width, opt.height));
  render::GifOptions options;
  options.fps = opt.fps.value_or(options.fps);
  options.loop = !opt.once;
  std::string bytes;
  try {
    bytes = encoder.encode(options);
  } catch (const render::GifError& e) {
    throw RuntimeFailure(e.what());
  }
  try {
    writeFileAtomically(opt.output, bytes);
  } catch (const FileError& e) {
    throw UsageError(e.what());
  }
  print("wrote " + opt.output + " (" + std::to_string(frames.size()) + " frames at " +
        std::to_string(options.fps) + " fps, " + (options.loop ? "looping" : "once") + ", " +
        std::to_string(opt.width) + "x" + std::to_string(opt.height) + ", " +
        std::to_string((bytes.size() + 512) / 1024) + " KiB, " + snapshotter.backendName() + ")\n");
}

void runSnapshot(const SnapshotOptions& opt, CommandMode mode) {
  if (opt.listPresets && mode == CommandMode::kCheckOnly) return;
  if (opt.listPresets) {
    for (const auto& name : presetNames()) print(name + '\n');
    return;
  }
  if (opt.output.empty())
    throw UsageError("snapshot needs -o OUT.png (or a directory with --sweep)");
  for (int size : {opt.width, opt.height}) checkImageSize(size);
  checkFontScale(opt.scale);
  backends::Backend backend;
  if (!backends::parseBackend(opt.backend, backend)) {
    throw UsageError("unknown backend " + quoteValue(opt.backend) + "; valid: osmesa, egl, auto");
  }
  const bool gif = isGif(opt.output);
  if (gif && opt.sweep.empty()) {
    throw UsageError("a GIF is an animation: give it --sweep PARAM:FROM:TO:STEP (or -o NAME.png)");
  }
  if (!gif && (opt.fps || opt.loop || opt.once)) {
    throw UsageError("--fps, --loop and --once are for an animated GIF (-o NAME.gif)");
  }
  if (opt.bounce && opt.sweep.empty()) throw UsageError("--bounce needs --sweep");
  if (opt.fps && (*opt.fps < 1 || *opt.fps > render::kMaxGifFps)) {
    throw UsageError("--fps must be within 1.." + std::to_string(render::kMaxGifFps) +
                     " (browsers slow a GIF of more to 10), got " + std::to_string(*opt.fps));
  }
  const AppState state = resolveState(opt);
  std::optional<Sweep> sweep =
      opt.sweep.empty() ? std::nullopt : std::optional<Sweep>(parseSweep(opt.sweep));
  if (sweep && opt.bounce) {
    if (sweep->values.size() * 2 > kMaxSweepFrames) {
      throw UsageError("--bounce would make more than " + std::to_string(kMaxSweepFrames) +
                       " frames");
    }
    // There and back: the values again, backwards, without repeating either end.
    std::vector<double>& v = sweep->values;
    if (v.size() > 2) {
      const std::vector<double> back(v.rbegin() + 1, v.rend() - 1);
      v.insert(v.end(), back.begin(), back.end());
    }
  }
  if (gif) {
    const double pixels = static_cast<double>(sweep->values.size()) * opt.width * opt.height;
    if (pixels > kMaxGifPixels) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "a GIF of %zu frames of %dx%d is %.1f million pixels; the limit is %.0f "
                    "million (e.g. 160 frames at 1280x720, 650 at 640x360)",
                    sweep->values.size(), opt.width, opt.height, pixels / 1e6, kMaxGifPixels / 1e6);
      throw UsageError(text);
    }
  }
  // Every frame's state is made and checked before the first renders, so a bad range
  // writes nothing.
  std::vector<AppState> frames;
  if (sweep) {
    for (double v : sweep->values) {
      AppState& frame = frames.emplace_back(state);
      *sweptField(frame, sweep->parameter) = v;
      try {
        labs::validateState(frame);
      } catch (const StateError& e) {
        throw UsageError("--sweep " + sweep->parameter + " = " + numberText(v) + ": " + e.what());
      }
    }
  }
  if (gif) {
    checkOutput(opt.output);
    checkParentDirectory(opt.output);
  } else if (sweep) {
    if (mode == CommandMode::kCheckOnly) return;  // before the directory is made
    std::error_code ec;
    std::filesystem::create_directories(opt.output, ec);
    if (ec) throw UsageError("cannot create directory " + opt.output + ": " + ec.message());
    for (std::size_t i = 0; i < frames.size(); ++i) checkOutput(framePath(opt.output, i));
  } else {
    checkOutput(opt.output);
  }
  if (mode == CommandMode::kCheckOnly) return;

  Snapshotter snapshotter(backend, opt.highContrast, opt.scale.value_or(1.0f));
  if (gif) {
    writeGif(snapshotter, frames, opt);
    return;
  }
  if (!sweep) {
    writeImage(snapshotter.render(state, opt.width, opt.height), opt.output);
    print("wrote " + opt.output + " (" + std::to_string(opt.width) + "x" +
          std::to_string(opt.height) + ", " + snapshotter.backendName() + ")\n");
    return;
  }
  // Each frame's PNG is encoded on a second thread while the next frame renders: encoding
  // is a quarter of a frame's time and needs no GL.
  std::future<void> writing;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    render::Image image = snapshotter.render(frames[i], opt.width, opt.height);
    const std::string path = framePath(opt.output, i);
    if (writing.valid()) writing.get();  // rethrows the previous frame's write error
    writing = std::async(std::launch::async,
                         [image = std::move(image), path] { writeImage(image, path); });
  }
  writing.get();
  print("wrote " + std::to_string(sweep->values.size()) + " frames to " + opt.output + "/ (" +
        sweep->parameter + " " + formatNumber(sweep->values.front()) + " .. " +
        formatNumber(sweep->values.back()) + ", " + snapshotter.backendName() + ")\n");
}

}  // namespace

void addSnapshotCommand(CLI::App& app, CommandMode mode) {
  auto opt = std::make_shared<SnapshotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "snapshot", "Render a scene headlessly (OSMesa or EGL) to PNG, or a numbered PNG series.");
  auto* preset = cmd->add_option("--preset", opt->preset, "start from a preset (--list-presets)");
  cmd->add_option("--state", opt->stateFile, "start from a state file (JSON, see README)")
      ->excludes(preset);
  std::vector<std::string> labNames;
  for (const auto& lab : labs::registry().all()) labNames.push_back(lab->name());
  cmd->add_option("--scene", opt->scene, labs::registry().namesText())
      ->check(CLI::IsMember(labNames));
  cmd->add_option("--azimuth", opt->azimuth, "gunner azimuth, degrees");
  cmd->add_option("--elevation", opt->elevation, "gunner elevation in [-90, 90], degrees");
  cmd->add_option("--euler", opt->euler, "SEQ A B C: gimbal sequence and angles, degrees")
      ->expected(4);
  cmd->add_option("--width", opt->width, "image width, 16..8192 (default 1280)")
      ->check(wholeNumber<int>());
  cmd->add_option("--height", opt->height, "image height, 16..8192 (default 720)")
      ->check(wholeNumber<int>());
  cmd->add_flag("--no-ui", opt->noUi, "leave out the ImGui panels");
  cmd->add_flag("--high-contrast", opt->highContrast,
                "the window's high-contrast theme (H): dark sky, opaque lines, boxed labels");
  cmd->add_option("--scale", opt->scale,
                  "the window's font scale for projectors, 0.5..3 (default 1: 20 px text)");
  cmd->add_option("--backend", opt->backend, "osmesa | egl | auto (default: OSMesa, then EGL)");
  cmd->add_option("-o,--output", opt->output,
                  "the PNG to write; with --sweep a directory of PNGs, or an animated GIF "
                  "(NAME.gif)");
  cmd->add_option("--sweep", opt->sweep,
                  "PARAM:FROM:TO:STEP, PARAM one of " + sweepParameterNames() +
                      ": write frame-0000.png, frame-0001.png, ... into the -o directory, or "
                      "the frames of the -o GIF");
  cmd->add_flag("--bounce", opt->bounce, "the sweep there and back");
  cmd->add_option("--fps", opt->fps, "the GIF's frames per second, 1..50 (default 25)")
      ->check(wholeNumber<int>());
  auto* loop = cmd->add_flag("--loop", opt->loop, "the GIF plays forever (the default)");
  cmd->add_flag("--once", opt->once, "the GIF plays once")->excludes(loop);
  cmd->add_flag("--list-presets", opt->listPresets, "list the presets and exit");
  cmd->footer(R"(Flags override the preset's or state file's values. The output is written to a
temporary file beside it and renamed, so a half-written PNG is never left behind.

EXAMPLES
  gimbal-lab snapshot --preset gunner-90 -o zenith.png
  gimbal-lab snapshot --preset gimbal-zyx-lock --euler ZYX 40 -90 15 -o minus90.png
  gimbal-lab snapshot --preset gunner-25 --sweep elevation:0:90:1 -o frames/
  gimbal-lab snapshot --preset gunner-25 --sweep elevation:0:90:1 --width 640 --height 360 \
      --bounce -o gunner.gif
  gimbal-lab snapshot --preset control-unwinding --sweep time:0:30:0.25 -o run/)");
  cmd->callback([opt, mode] { runSnapshot(*opt, mode); });
}

}  // namespace gimbal::cli
