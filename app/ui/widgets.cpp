#include "ui/widgets.hpp"

#include <imgui_internal.h>  // FindRenderedTextEnd: a label's shown part

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "text/number_text.hpp"

namespace gimbal::ui {

float uiUnit() { return ImGui::GetFontSize() / 20.0f; }

namespace {

// While it lives, the window's font is shrunk by `fits` (the room over the width wanted)
// when that is under 1: something too wide for its panel (a large font scale on a small
// screen) drawn smaller instead of cut.
class ShrinkToFit {
 public:
  explicit ShrinkToFit(float fits) : shrunk_(fits < 1.0f) {
    if (shrunk_) ImGui::SetWindowFontScale(fits);
  }
  ~ShrinkToFit() {
    if (shrunk_) ImGui::SetWindowFontScale(1.0f);
  }
  ShrinkToFit(const ShrinkToFit&) = delete;
  ShrinkToFit& operator=(const ShrinkToFit&) = delete;

 private:
  bool shrunk_;
};

}  // namespace

void bigText(const PanelStyle& style, const ImVec4& color, const char* text) {
  if (style.bigFont) ImGui::PushFont(style.bigFont);
  {
    const ShrinkToFit shrink(roomLeft() / ImGui::CalcTextSize(text).x);
    ImGui::TextColored(color, "%s", text);
  }
  if (style.bigFont) ImGui::PopFont();
}

float bigTextWidth(const PanelStyle& style, const char* text) {
  if (style.bigFont) ImGui::PushFont(style.bigFont);
  const float width = ImGui::CalcTextSize(text).x;
  if (style.bigFont) ImGui::PopFont();
  return width;
}

void lamp(const char* name, bool lit, const ImVec4& color) {
  const ImVec2 text = ImGui::CalcTextSize(name);
  const ImVec2 pad(6.0f * uiUnit(), 1.0f * uiUnit());
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImVec2 end(at.x + text.x + 2 * pad.x, at.y + text.y + 2 * pad.y);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (lit) {
    draw->AddRectFilled(at, end, ImGui::GetColorU32(color), 3.0f * uiUnit());
  } else {
    draw->AddRect(at, end, ImGui::GetColorU32(kDim), 3.0f * uiUnit());
  }
  draw->AddText(ImVec2(at.x + pad.x, at.y + pad.y),
                ImGui::GetColorU32(lit ? ImVec4(0, 0, 0, 1) : kDim), name);
  ImGui::Dummy(ImVec2(end.x - at.x, end.y - at.y));
}

namespace {

Transcript* currentTranscript = nullptr;

}  // namespace

Transcript::Transcript() : outer_(currentTranscript) { currentTranscript = this; }
Transcript::~Transcript() { currentTranscript = outer_; }

void Transcript::append(const std::string& paragraph) {
  if (currentTranscript) currentTranscript->text_ += paragraph + "\n";
}

std::vector<std::string> wrapLines(std::string_view text, float width,
                                   const std::function<float(std::string_view)>& measure) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line;
    for (std::size_t at = start; at < end;) {
      // A word runs to a space, unless what the space parts is an "=" and what it follows
      // (a line may end with "=", as in typeset mathematics, but never start with one), an
      // opening bracket and what it opens, or a number and its unit.
      const auto spaceAfter = [&](std::size_t from) { return std::min(text.find(' ', from), end); };
      std::size_t space = spaceAfter(at);
      std::string_view piece = text.substr(at, space - at);
      while (space < end) {
        const std::size_t next = spaceAfter(space + 1);
        const std::string_view following = text.substr(space + 1, next - space - 1);
        // (Two spaces in a row part an empty word.)
        const bool glued = (!piece.empty() && piece.back() == '(') || following == "=" ||
                           following.rfind("°", 0) == 0;
        if (!glued) break;
        piece = following;
        space = next;
      }
      std::string_view word = text.substr(at, space - at);
      std::string joint = line.empty() ? "" : " ";
      // A word wider than the line (a product of factors) breaks after a "·" instead. (An
      // empty word, between two spaces in a row, keeps its space.)
      for (bool first = true; first || !word.empty(); first = false) {
        std::size_t take = word.size();
        if (measure(word) > width) {
          const std::size_t dot = word.find("·");
          if (dot != std::string_view::npos) take = dot + std::string_view("·").size();
        }
        const std::string_view part = word.substr(0, take);
        const std::string candidate = line + joint + std::string(part);
        if (!line.empty() && measure(candidate) > width) {
          lines.push_back(line);
          line = std::string(part);
        } else {
          line = candidate;
        }
        word.remove_prefix(take);
        joint = "";
      }
      at = space + 1;
    }
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

namespace {

float textWidth(std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; }

// The panel's visible right edge, in the window's coordinates (as GetCursorPosX): less the
// padding and a vertical scrollbar's width, so rows fit whether or not one shows.
float visibleRight() {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetScrollX() + ImGui::GetWindowWidth() - style.WindowPadding.x -
         style.ScrollbarSize;
}

void wrappedText(const ImVec4& color, const char* text) {
  const float width = std::max(roomLeft(), 10.0f * uiUnit());
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  for (const std::string& line : wrapLines(text, width, textWidth))
    ImGui::TextUnformatted(line.c_str());
  ImGui::PopStyleColor();
}

// An ImGui label that shows `text` over lines no wider than `width`, its ID still `text`'s
// whatever the lines (a header keeps its open state, a button its press).
std::string brokenLabel(const char* text, float width) {
  std::string label;
  for (const std::string& line : wrapLines(text, width, textWidth)) {
    label += (label.empty() ? "" : "\n") + line;
  }
  return label + "###" + text;
}

}  // namespace

float roomLeft() { return visibleRight() - ImGui::GetCursorPosX(); }

bool collapsingHeader(const char* title, bool* open, ImGuiTreeNodeFlags flags) {
  const ImGuiStyle& style = ImGui::GetStyle();
  // The arrow and the padding before the text, and the close button's room if it has one.
  const float inset = ImGui::GetFontSize() + 2 * style.FramePadding.x +
                      (open ? ImGui::GetFontSize() + style.FramePadding.x : 0.0f);
  const std::string label = brokenLabel(title, roomLeft() - inset);
  return open ? ImGui::CollapsingHeader(label.c_str(), open, flags)
              : ImGui::CollapsingHeader(label.c_str(), flags);
}

SliderPlace placeSlider(const char* label, float preferred) {
  const float labelWidth = ImGui::CalcTextSize(label, nullptr, true).x;
  const float beside =
      roomLeft() - (labelWidth > 0 ? ImGui::GetStyle().ItemInnerSpacing.x : 0.0f) - labelWidth;
  SliderPlace place{label, std::min(preferred, beside)};
  if (place.width < 80 * uiUnit() && labelWidth > 0) {
    wrappedText(ImGui::GetStyleColorVec4(ImGuiCol_Text),
                std::string(label, ImGui::FindRenderedTextEnd(label)).c_str());
    place.label = std::string("###") + label;
    place.width = std::min(preferred, roomLeft());
  }
  ImGui::SetNextItemWidth(place.width);
  return place;
}

bool button(const char* label) {
  const float padding = 2 * ImGui::GetStyle().FramePadding.x;
  if (buttonWidth(label) <= roomLeft()) return ImGui::Button(label);
  return ImGui::Button(brokenLabel(label, roomLeft() - padding).c_str());
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

float radioButtonWidth(const char* label) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
         ImGui::CalcTextSize(label, nullptr, true).x;
}

void sameLineIfFits(float width) {
  const float lastRight = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
  if (lastRight + ImGui::GetStyle().ItemSpacing.x + width <= visibleRight()) ImGui::SameLine();
}

void terms(const std::vector<Term>& row) {
  bool first = true;
  for (const Term& term : row) {
    if (term.text.empty()) continue;
    if (!first) sameLineIfFits(ImGui::CalcTextSize(term.text.c_str()).x);
    wrappedText(term.color, term.text.c_str());
    first = false;
  }
}

namespace {

void wrappedFormat(const ImVec4& color, const char* format, va_list args) {
  char text[1024];
  std::vsnprintf(text, sizeof text, format, args);
  Transcript::append(text);
  wrappedText(color, text);
}

}  // namespace

void wrapped(const ImVec4& color, const char* format, ...) {
  va_list args;
  va_start(args, format);
  wrappedFormat(color, format, args);
  va_end(args);
}

void wrapped(const char* format, ...) {
  va_list args;
  va_start(args, format);
  wrappedFormat(ImGui::GetStyleColorVec4(ImGuiCol_Text), format, args);
  va_end(args);
}

void numberTable(const char* id, const Eigen::MatrixXd& m, int decimals,
                 const std::function<ImVec4(Eigen::Index, Eigen::Index)>& color) {
  // Fewer decimals where the table would be wider than the panel (a big font in a narrow
  // sidebar), down to one, and then a smaller font: its columns all as wide as the widest
  // entry.
  const auto tableWidth = [&](int d) {
    float widest = 0.0f;
    for (Eigen::Index i = 0; i < m.size(); ++i) {
      char cell[48];
      std::snprintf(cell, sizeof cell, "% .*f", d, printable(m.data()[i], d));
      widest = std::max(widest, ImGui::CalcTextSize(cell).x);
    }
    return static_cast<float>(m.cols()) * (widest + 2 * ImGui::GetStyle().CellPadding.x + 1.0f);
  };
  while (decimals > 1 && tableWidth(decimals) > roomLeft()) --decimals;
  const ShrinkToFit shrink(roomLeft() / tableWidth(decimals));
  if (!ImGui::BeginTable(id, static_cast<int>(m.cols()),
                         ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedSame |
                             ImGuiTableFlags_NoHostExtendX)) {
    return;
  }
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    ImGui::TableNextRow();
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      ImGui::TableNextColumn();
      ImGui::TextColored(color ? color(r, c) : ImVec4(1, 1, 1, 1), "% .*f", decimals,
                         printable(m(r, c), decimals));
    }
  }
  ImGui::EndTable();
}

namespace {

// One line of textWithBars.
void lineWithBars(const std::string& text) {
  static const std::string kMacron = "\u0304";
  std::string plain;
  std::vector<std::size_t> barred;  // where in `plain` each barred letter ends
  for (std::size_t at = 0;;) {
    const std::size_t mark = text.find(kMacron, at);
    plain += text.substr(at, mark - at);
    if (mark == std::string::npos) break;
    barred.push_back(plain.size());
    at = mark + kMacron.size();
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::TextUnformatted(plain.c_str());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float size = ImGui::GetFontSize();
  const ImU32 color = ImGui::GetColorU32(ImGuiCol_Text);
  for (const std::size_t end : barred) {
    // The letter before the mark: its bytes back to the start of its UTF-8 sequence.
    std::size_t begin = end - 1;
    while (begin > 0 && (static_cast<unsigned char>(plain[begin]) & 0xC0) == 0x80) --begin;
    const float left = origin.x + ImGui::CalcTextSize(plain.c_str(), plain.c_str() + begin).x;
    const float right = origin.x + ImGui::CalcTextSize(plain.c_str(), plain.c_str() + end).x;
    const float y = origin.y + 0.06f * size;
    draw->AddLine(ImVec2(left + 0.1f * size, y), ImVec2(right - 0.05f * size, y), color,
                  std::max(1.0f, 0.07f * size));
  }
}

}  // namespace

void textWithBars(const std::string& text) {
  for (const std::string& line : wrapLines(text, std::max(roomLeft(), 10.0f * uiUnit()), textWidth))
    lineWithBars(line);
}

void hiddenUntilRevealed(const char* what) {
  wrapped(ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), "%s: reveal to see", what);
}

ImVec4 mix(const ImVec4& a, const ImVec4& b, float t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), 1.0f};
}

double printable(double x, int decimals) {
  return std::abs(x) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : x;
}

void Widgets::remember(const char* name, float frameWidth) {
  if (!rects) return;
  // The slider's frame, without its label: where a click sets the value.
  const ImVec2 min = ImGui::GetItemRectMin();
  const ImVec2 size = ImGui::GetItemRectSize();
  (*rects)[name] = ImVec4(min.x, min.y, frameWidth, size.y);
}

void Widgets::angle(const char* label, const char* name, double& value, double min, double max,
                    bool clamp) {
  // Within 1° of a multiple of 90° (a lock, the zenith) more digits, so that 89.99 does
  // not read as 90.0.
  const double fromSpecial = std::abs(value - 90.0 * std::round(value / 90.0));
  char format[16];
  std::snprintf(format, sizeof format, "%%.%df°",
                fromSpecial > 0.0 && fromSpecial < 1.0 ? decimalsApart(fromSpecial, 3) : 1);
  number(label, name, value, min, max, format,
         clamp ? ImGuiSliderFlags_AlwaysClamp : ImGuiSliderFlags_None);
}

void Widgets::number(const char* label, const char* name, double& value, double min, double max,
                     const char* format, int flags) {
  const SliderPlace place = placeSlider(label, 220 * uiUnit());
  const double before = value;
  if (ImGui::SliderScalar(place.label.c_str(), ImGuiDataType_Double, &value, &min, &max, format,
                          flags)) {
    // Ctrl+click entry reads "1e999" as infinity: no number.
    if (std::isfinite(value)) {
      changed = true;
    } else {
      value = before;
    }
  }
  remember(name, place.width);
}

void Widgets::triple(const char* label, const char* name, double* values, double min, double max,
                     const char* format, int flags) {
  const SliderPlace place = placeSlider(label, 220 * uiUnit());
  const std::array<double, 3> before = {values[0], values[1], values[2]};
  if (ImGui::SliderScalarN(place.label.c_str(), ImGuiDataType_Double, values, 3, &min, &max, format,
                           flags)) {
    changed = true;
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(values[i])) values[i] = before[static_cast<std::size_t>(i)];
    }
  }
  remember(name, place.width);
}

void Widgets::snaps(const char* what, double& value, std::initializer_list<double> degrees) {
  std::vector<std::pair<std::string, double>> named;
  for (double d : degrees) {
    char label[16];
    std::snprintf(label, sizeof label, "%g°", d);
    named.emplace_back(label, d);
  }
  choices((std::string("snap ") + what).c_str(), value, named);
}

void Widgets::choices(const char* what, double& value,
                      const std::vector<std::pair<std::string, double>>& named) {
  ImGui::Text("%s:", what);
  for (const auto& [label, v] : named) {
    sameLineIfFits(buttonWidth(label.c_str()));
    if (ImGui::Button(label.c_str())) {
      value = v;
      changed = true;
    }
  }
}

bool checkbox(const char* label, bool& value) {
  if (radioButtonWidth(label) <= roomLeft()) return ImGui::Checkbox(label, &value);
  // Too long for the row: the box, and beside it the label wrapped in a column of its own.
  ImGui::PushID(label);
  const bool clicked = ImGui::Checkbox("##box", &value);
  ImGui::PopID();
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::BeginGroup();
  wrapped("%s", label);
  ImGui::EndGroup();
  return clicked;
}

void Widgets::checkbox(const char* label, bool& value) {
  if (ui::checkbox(label, value)) changed = true;
}

}  // namespace gimbal::ui
