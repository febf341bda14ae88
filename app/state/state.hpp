// The UI state: everything a preset, a state file, the sliders or the command line set.
// It mirrors the state file's sections: which lab is shown, one section per lab, the
// camera and the panels. It is the single input of a frame; each lab derives its core
// model and its scene from it. The labs' sections are the labs' own types
// (app/labs/<name>/<name>_state.hpp): this room names none of them.
#pragma once

#include <any>
#include <map>
#include <optional>
#include <string>
#include <typeindex>

#include "scene/camera.hpp"

namespace gimbal {

// The labs' sections, each found by its type (GunnerState, ...). A section nobody has set
// reads as its type's defaults, so an empty LabSections is every lab at its defaults.
class LabSections {
 public:
  template <class Section>
  Section& get() {
    auto [at, added] = sections_.try_emplace(typeid(Section));
    if (added) at->second = Section{};
    return std::any_cast<Section&>(at->second);
  }
  template <class Section>
  const Section& get() const {
    const auto at = sections_.find(typeid(Section));
    if (at != sections_.end()) return std::any_cast<const Section&>(at->second);
    static const Section defaults{};
    return defaults;
  }

 private:
  std::map<std::type_index, std::any> sections_;
};

struct AppState {
  // The state file's "scene": the name of the lab shown ("gunner"), or empty for the
  // registry's first lab (labs/registry.hpp), which is what a default state shows.
  std::string lab;
  LabSections sections;
  // A camera placed in the world, or none: the lab's own automatic view ("auto").
  std::optional<scene::Camera> camera;
  bool showPanels = true;  // ImGui panels drawn into the framebuffer

  template <class Section>
  Section& section() {
    return sections.get<Section>();
  }
  template <class Section>
  const Section& section() const {
    return sections.get<Section>();
  }
};

}  // namespace gimbal
