#include "ui/sequence_picker.hpp"

#include <imgui.h>

#include <string>

#include "core/gimbal_model.hpp"

namespace gimbal::ui {

void sequencePicker(EulerSequence& seq, double& first, double& third, Widgets& widgets) {
  const std::string active = seq.name();
  ImGui::SetNextItemWidth(100 * uiUnit());
  if (ImGui::BeginCombo("##sequence", active.c_str())) {
    const auto& names = EulerSequence::allNames();
    const std::size_t half = names.size() / 2;  // 12 intrinsic, then 12 extrinsic
    for (std::size_t i = seq.intrinsic ? 0 : half; i < (seq.intrinsic ? half : names.size()); ++i) {
      if (ImGui::Selectable(names[i].c_str(), active == names[i])) {
        seq = *EulerSequence::parse(names[i]);
        widgets.changed = true;
      }
    }
    ImGui::EndCombo();
  }
  for (const bool intrinsic : {true, false}) {
    const char* kind = intrinsic ? "intrinsic" : "extrinsic";
    sameLineIfFits(radioButtonWidth(kind));
    if (ImGui::RadioButton(kind, seq.intrinsic == intrinsic) && seq.intrinsic != intrinsic) {
      switchKind(seq, first, third);
      widgets.changed = true;
    }
  }
}

}  // namespace gimbal::ui
