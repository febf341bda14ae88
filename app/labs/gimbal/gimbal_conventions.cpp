#include "labs/gimbal/gimbal_conventions.hpp"

#include <imgui.h>

#include <string>

#include "core/conventions.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs::gimbal_lab {

using namespace gimbal::ui;

namespace {

// Four decimals read at a glance; `gimbal-lab convert --to equivalents` prints twelve, for
// pasting where the matrix must come back to 1e-12.
constexpr int kPanelDecimals = 4;

// The tool's name, a button that copies its code, the code, and the note, dimmed; or the
// reason it cannot write the rotation.
void toolEntry(const ToolExpression& t) {
  ImGui::PushID(t.tool.c_str());
  wrapped(kDim, "%s", t.tool.c_str());
  if (t.expressible()) {
    ui::sameLineIfFits(ui::buttonWidth("copy"));  // a small button is as wide as a button
    if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(t.code.c_str());
    // wrapped(): at the panel's visible edge (a wide quaternion row scrolls the section
    // sideways) and never inside a number.
    wrapped(ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s", t.code.c_str());
  } else {
    ImGui::SameLine();
    wrapped(kDim, "(cannot)");
  }
  wrapped(kDim, "%s", t.note.c_str());
  ImGui::PopID();
}

void quaternionRow(const char* label, const Eigen::Vector4d& v) {
  wrapped("%-24s (% .4f, % .4f, % .4f, % .4f)", label, printable(v[0]), printable(v[1]),
          printable(v[2]), printable(v[3]));
}

}  // namespace

void drawConventions(const GimbalModel& model) {
  if (!ui::collapsingHeader("in other tools: scipy, Eigen, MATLAB, three.js, ...")) return;
  if (model.passive) wrapped(kDim, "(of the active R: every tool here takes R, not C)");
  ImGui::PushID("conventions");
  for (const ToolExpression& t :
       eulerEquivalents(model.sequence, model.angles, model.R, kPanelDecimals)) {
    toolEntry(t);
  }
  ImGui::Separator();
  const QuaternionConventions q = quaternionConventions(model.product, kPanelDecimals);
  quaternionRow("Hamilton, scalar last", q.hamiltonScalarLast);
  quaternionRow("Hamilton, scalar first", q.hamiltonScalarFirst);
  quaternionRow("JPL (the conjugate)", q.jpl);
  ImGui::PushID("quaternion");
  for (const ToolExpression& t : q.tools) toolEntry(t);
  ImGui::PopID();
  ImGui::PopID();
}

}  // namespace gimbal::labs::gimbal_lab
