// Every lab's view of a state: the input is a state file. Invariant: for every state the
// parser accepts, each lab's scene and panels (drawn on a bare ImGui context) show only
// finite numbers (tests/support/finite_numbers.hpp).
#include <imgui.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "finite_numbers.hpp"
#include "imgui_context.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gimbal;
  if (!ImGui::GetCurrentContext()) test::createBareImGui();  // one for the whole run
  AppState state;
  try {
    state = labs::stateFromJson(std::string(reinterpret_cast<const char*>(data), size), {});
  } catch (const StateError&) {
    return 0;  // fuzz_state checks the refusals
  }
  for (const auto& lab : labs::registry().all()) {
    AppState shown = state;
    shown.lab = lab->name();
    const std::unique_ptr<labs::LabView> view = lab->view(shown);
    if (!test::sceneProblem(view->scene(lab->cameraFor(shown, 16.0f / 9))).empty()) std::abort();
    if (test::showsANonFiniteNumber(test::panelText(shown, *view))) std::abort();
  }
  return 0;
}
