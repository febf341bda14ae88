#include "ui/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ui/widgets.hpp"

namespace gimbal::ui {

namespace {

bool usable(double v, bool logY) { return std::isfinite(v) && (!logY || v > 0.0); }

double axisValue(double v, bool logY) { return logY ? std::log10(v) : v; }

void formatTick(char* text, std::size_t size, double v, bool logY) {
  if (logY) {
    std::snprintf(text, size, "1e%d", static_cast<int>(std::lround(std::log10(v))));
  } else {
    std::snprintf(text, size, "%.3g", v);
  }
}

}  // namespace

PlotRange plotRange(const PlotOptions& options, const std::vector<PlotSeries>& series) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const PlotSeries& s : series) {
    for (double v : *s.y) {
      if (!usable(v, options.logY)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = hi = options.logY ? 1.0 : 0.0;  // no data
  if (options.logY) {                                   // whole decades
    lo = std::pow(10.0, std::floor(std::log10(lo)));
    hi = std::pow(10.0, std::ceil(std::log10(hi)));
    if (hi <= lo) hi = lo * 10.0;
  } else if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    lo -= 1.0;
    hi += 1.0;
  }
  return {options.yMin.value_or(lo), options.yMax.value_or(hi)};
}

void plot(const PlotOptions& options, const std::vector<double>& x,
          const std::vector<PlotSeries>& series) {
  const float u = uiUnit();
  const float width = options.size.x > 0 ? options.size.x * u : ImGui::GetContentRegionAvail().x;
  // The frame's own height; the title and legend lines above it add to the item's.
  const float baseHeight = options.size.y * u;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float textHeight = ImGui::GetTextLineHeight();

  const PlotRange range = plotRange(options, series);
  const double y0 = axisValue(range.min, options.logY), y1 = axisValue(range.max, options.logY);
  // Ticks: the ends, and on a log axis the decades between, as many as fit a label each.
  std::vector<double> ticks = {range.min, range.max};
  if (options.logY) {
    const double room = (baseHeight - 3 * textHeight) / (1.2 * textHeight);  // labels that fit
    const double every = std::max(1.0, std::ceil((y1 - y0) / std::max(room - 1.0, 1.0)));
    for (double d = std::ceil(y0) + every; d < y1 - 0.5 * every; d += every) {
      ticks.push_back(std::pow(10.0, d));
    }
  }
  char label[32];
  float labelWidth = options.yLabelWidth * u;
  for (double t : ticks) {
    formatTick(label, sizeof label, t, options.logY);
    labelWidth = std::max(labelWidth, ImGui::CalcTextSize(label).x);
  }
  const float left = origin.x + labelWidth + 8 * u, right = origin.x + width - 8 * u;
  // The title, over lines as wide as the frame; the legend: each series' entry (its colour's
  // dash and its label) after the title or the entry before it if it fits before the frame's
  // right edge, else on a new line.
  const std::vector<std::string> titleLines = wrapLines(
      options.title, right - left,
      [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; });
  std::vector<ImVec2> legendAt;
  float legendX = left + ImGui::CalcTextSize(titleLines.back().c_str()).x + 16 * u;
  int legendLines = static_cast<int>(titleLines.size());
  for (const PlotSeries& s : series) {
    const float entry = 18 * u + ImGui::CalcTextSize(s.label.c_str()).x;
    if (legendX + entry > right && legendX > left) {
      ++legendLines;
      legendX = left;
    }
    legendAt.emplace_back(legendX, origin.y + static_cast<float>(legendLines - 1) * textHeight);
    legendX += entry + 16 * u;
  }
  const float header = static_cast<float>(legendLines) * textHeight;
  const ImVec2 size(width, baseHeight + header - textHeight);
  ImGui::Dummy(size);
  const float top = origin.y + header + 4 * u, bottom = origin.y + size.y - textHeight - 2 * u;
  const ImU32 frame = ImGui::GetColorU32(ImGuiCol_Border);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  const ImU32 dim = ImGui::GetColorU32(ImGuiCol_TextDisabled);

  for (std::size_t i = 0; i < titleLines.size(); ++i) {
    draw->AddText(ImVec2(left, origin.y + static_cast<float>(i) * textHeight), text,
                  titleLines[i].c_str());
  }
  draw->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom),
                      ImGui::GetColorU32(ImGuiCol_FrameBg));
  if (x.size() < 2) return;

  const double x0 = x.front(), x1 = x.back();
  const auto px = [&](double v) {
    return left + static_cast<float>((v - x0) / (x1 - x0)) * (right - left);
  };
  const auto py = [&](double v) {
    const double a = (axisValue(v, options.logY) - y0) / (y1 - y0);
    return bottom - static_cast<float>(std::clamp(a, 0.0, 1.0)) * (bottom - top);
  };

  for (const PlotSpan& span : options.spans) {
    draw->AddRectFilled(ImVec2(px(std::max(span.from, x0)), top),
                        ImVec2(px(std::min(span.to, x1)), bottom), ImGui::GetColorU32(span.color));
  }
  for (double t : ticks) {
    const float y = py(t);
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), ImGui::GetColorU32(ImGuiCol_TableBorderLight));
    formatTick(label, sizeof label, t, options.logY);
    const ImVec2 w = ImGui::CalcTextSize(label);
    draw->AddText(ImVec2(left - w.x - 4 * u, y - textHeight / 2), dim, label);
  }
  for (const PlotLine& line : options.lines) {
    if (!usable(line.y, options.logY)) continue;
    const float y = py(line.y);
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), ImGui::GetColorU32(line.color), 1.5f * u);
    if (!line.label.empty()) {
      const ImVec2 w = ImGui::CalcTextSize(line.label.c_str());
      draw->AddText(ImVec2(right - w.x - 2 * u, y - textHeight), ImGui::GetColorU32(line.color),
                    line.label.c_str());
    }
  }
  formatTick(label, sizeof label, x0, false);
  draw->AddText(ImVec2(left, bottom + 1 * u), dim, label);
  formatTick(label, sizeof label, x1, false);
  draw->AddText(ImVec2(right - ImGui::CalcTextSize(label).x, bottom + 1 * u), dim, label);

  // Each series as polylines broken at unusable values, at most two points per pixel
  // column (the first and the last value landing in it) so long runs stay cheap.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const ImU32 color = ImGui::GetColorU32(s.color);
    std::vector<ImVec2> points;
    const auto flush = [&] {
      if (points.size() >= 2) {
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), color, 0, 2.0f * u);
      }
      points.clear();
    };
    const std::size_t n = std::min(x.size(), s.y->size());
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*s.y)[i];
      if (!usable(v, options.logY)) {
        flush();
        continue;
      }
      const ImVec2 p(px(x[i]), py(v));
      if (points.size() >= 2 && std::floor(points.back().x) == std::floor(p.x) &&
          std::floor(points[points.size() - 2].x) == std::floor(p.x)) {
        points.back() = p;
      } else {
        points.push_back(p);
      }
    }
    flush();
    const ImVec2 at = legendAt[k];
    draw->AddLine(ImVec2(at.x, at.y + textHeight / 2), ImVec2(at.x + 14 * u, at.y + textHeight / 2),
                  color, 3.0f * u);
    draw->AddText(ImVec2(at.x + 18 * u, at.y), text, s.label.c_str());
  }
  if (options.cursorX) {
    const float cx = px(std::clamp(*options.cursorX, x0, x1));
    draw->AddLine(ImVec2(cx, top), ImVec2(cx, bottom), text, 1.5f * u);
  }
  draw->AddRect(ImVec2(left, top), ImVec2(right, bottom), frame);
}

}  // namespace gimbal::ui
