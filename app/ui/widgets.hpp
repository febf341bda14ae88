// ImGui building blocks shared by every lab's panel: the fixed corner panels, the colours
// that carry meaning, big readouts, degree sliders and snap buttons. Plain ImGui calls
// with no knowledge of the state or the labs, run between NewFrame and Render.
#pragma once

#include <imgui.h>

#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gimbal::ui {

// Colours with a meaning, the same in every panel.
inline const ImVec4 kGood{0.35f, 0.90f, 0.40f, 1.0f};
inline const ImVec4 kWarn{1.00f, 0.72f, 0.20f, 1.0f};
inline const ImVec4 kBad{1.00f, 0.30f, 0.25f, 1.0f};
inline const ImVec4 kPinned{1.00f, 0.10f, 0.90f, 1.0f};  // the scenes' lock highlight
inline const ImVec4 kCarrier{0.30f, 0.85f, 1.00f, 1.0f};
inline const ImVec4 kDim{0.75f, 0.75f, 0.78f, 1.0f};
inline const ImVec4 kQuestion{1.00f, 0.85f, 0.30f, 1.0f};
inline const ImVec4 kAnswer{0.55f, 0.95f, 1.00f, 1.0f};
inline const ImVec4 kFail{1.00f, 0.45f, 0.40f, 1.0f};

// How panels are drawn this frame.
struct PanelStyle {
  ImFont* bigFont = nullptr;  // large readouts; null: the body font
  bool highContrast = false;  // opaque panels
};

// The size unit of the panels: 1 at the 20 px body font, larger when the font is scaled.
float uiUnit();

// `text` in the big font, smaller where the panel is too narrow for it.
void bigText(const PanelStyle& style, const ImVec4& color, const char* text);
// How wide bigText() draws `text` where there is room.
float bigTextWidth(const PanelStyle& style, const char* text);
// A warning lamp: `name` on a box of `color` when lit, outlined and dim when dark.
void lamp(const char* name, bool lit, const ImVec4& color);
// printf-style text in `color`, wrapped at the panel's width between words only, so a
// number is never split ("0." / "000").
void wrapped(const ImVec4& color, const char* format, ...) IM_FMTARGS(2);
// The same in the theme's text colour.
void wrapped(const char* format, ...) IM_FMTARGS(1);
// `text` broken into lines no wider than `width` as `measure` gives widths: at spaces and
// newlines only, and never before an "=", after an opening bracket or before a unit that
// starts with "°" (so "dγ/dt =" and "13.8 °/s" stay whole); a word wider than `width` breaks
// after a "·" (a product of factors) if it has one, else keeps a line of its own.
std::vector<std::string> wrapLines(std::string_view text, float width,
                                   const std::function<float(std::string_view)>& measure);

// The width a row has from the cursor to the panel's visible edge (wider rows would scroll
// the panel sideways).
float roomLeft();
// Puts the next piece of a row, `width` wide, beside the last item if it fits before the
// panel's edge, else on the next line: rows of coloured terms or buttons wrap between pieces.
void sameLineIfFits(float width);
// ImGui's CollapsingHeader with `title` broken over lines that fit the panel (a taller
// header), its open state kept by the title whatever the lines: a long title is not cut.
bool collapsingHeader(const char* title, bool* open = nullptr, ImGuiTreeNodeFlags flags = 0);
// Where a slider (or a combo box) with `label` goes: beside the label, `preferred` wide or
// less so that both fit the panel; where it would be under 80 units wide so, the label on
// lines of its own above it. Sets the next item's width; gives the label to pass to ImGui.
struct SliderPlace {
  std::string label;
  float width;
};
SliderPlace placeSlider(const char* label, float preferred);
// ImGui's Button, its label broken over lines where it is wider than the panel.
bool button(const char* label);
// ImGui's Checkbox, its label wrapped beside the box where the row is too narrow for it.
bool checkbox(const char* label, bool& value);
// The widths of a button and a radio button with `label`, as ImGui lays them out.
float buttonWidth(const char* label);
float radioButtonWidth(const char* label);
// A row of terms, each in its colour, wrapped between terms (and within a term at spaces,
// as wrapped() does, when one alone is wider than the panel); empty terms are left out.
struct Term {
  std::string text;
  ImVec4 color;
};
void terms(const std::vector<Term>& row);

// While one is alive, wrapped() also appends each paragraph it draws here, one a line:
// what tests read of the lessons' text, as the panel shows it.
class Transcript {
 public:
  Transcript();
  ~Transcript();
  Transcript(const Transcript&) = delete;
  Transcript& operator=(const Transcript&) = delete;
  const std::string& text() const { return text_; }
  static void append(const std::string& paragraph);

 private:
  std::string text_;
  Transcript* outer_;
};

// A matrix as a bordered table of numbers with `decimals` decimals (fewer if the table would
// not fit the panel), each entry in the colour `color` gives it (white when there is none).
void numberTable(const char* id, const Eigen::MatrixXd& m, int decimals,
                 const std::function<ImVec4(Eigen::Index, Eigen::Index)>& color = nullptr);

// Text whose combining macrons (U+0304, as in "Q̄") are drawn as bars over the letters
// before them, above a capital's top (the font's own macron, made for lower case, would sit
// on it); wrapped as wrapped() wraps.
void textWithBars(const std::string& text);

// A readout kept from view while the lesson question it answers is open.
void hiddenUntilRevealed(const char* what);

// The colour `t` of the way from a to b, opaque.
ImVec4 mix(const ImVec4& a, const ImVec4& b, float t);

// Rounds away the sign of a value that prints as zero at `decimals` ("-0.0000").
double printable(double x, int decimals = 4);

// Screen rectangles of named controls, for tests that send real mouse events to them.
using WidgetRects = std::map<std::string, ImVec4>;  // name → (x, y, width, height)

// Editing widgets that record whether they changed something and where they are.
struct Widgets {
  WidgetRects* rects = nullptr;  // filled when not null
  bool changed = false;

  // A degree slider; Ctrl+click types an exact value (ImGui's default). `clamp` keeps typed
  // values inside the range too, for angles whose range the state requires. `name` keys
  // the slider's rectangle.
  void angle(const char* label, const char* name, double& value, double min, double max,
             bool clamp = false);
  // A number slider with a printf `format` ("%.2f s"); `flags` as ImGui's sliders take
  // them (clamped typing by default, ImGuiSliderFlags_Logarithmic for gains over decades).
  void number(const char* label, const char* name, double& value, double min, double max,
              const char* format, int flags = ImGuiSliderFlags_AlwaysClamp);
  // Three numbers in one row (a vector, or a diagonal), each within [min, max].
  void triple(const char* label, const char* name, double* values, double min, double max,
              const char* format, int flags = ImGuiSliderFlags_AlwaysClamp);
  // "snap WHAT: [0°] [25°] ...": a button per value.
  void snaps(const char* what, double& value, std::initializer_list<double> degrees);
  // "WHAT: [label] [label] ...": a button per named value.
  void choices(const char* what, double& value,
               const std::vector<std::pair<std::string, double>>& named);
  void checkbox(const char* label, bool& value);

 private:
  void remember(const char* name, float frameWidth);
};

}  // namespace gimbal::ui
