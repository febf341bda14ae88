#include "labs/lessons.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gimbal::labs {

Lessons::Lessons(Labs& labs, std::vector<LessonChapter> chapters) : labs_(labs) {
  for (LessonChapter& chapter : chapters) append(std::move(chapter));
  if (steps_.empty()) throw std::logic_error("no lesson steps");
}

void Lessons::append(LessonChapter chapter) {
  for (LessonStepSource& step : chapter.steps) {
    Lab* lab = &labs_.of(step.lab);
    steps_.push_back({lab, std::move(step)});
  }
}

void Lessons::concealAnswers() {
  const bool asking = active_ && !revealed_ && !ended_;
  for (const auto& lab : labs_.all()) {
    lab->conceal(asking && lab.get() == &stepLab() ? concealedFlags(current(), stepLab()) : 0);
  }
}

void Lessons::open(AppState& state) {
  const Lab* shown = &labs_.of(state.lab);
  if (visited_ && !ended_ && &stepLab() == shown) {
    go(step_, state);
    return;
  }
  const auto first = std::find_if(steps_.begin(), steps_.end(),
                                  [shown](const Entry& e) { return e.lab == shown; });
  go(first == steps_.end() ? 0 : static_cast<int>(first - steps_.begin()), state);
}

void Lessons::close() {
  active_ = false;
  concealAnswers();
}

void Lessons::go(int step, AppState& state) {
  step_ = std::clamp(step, 0, stepCount() - 1);
  active_ = true;
  visited_ = true;
  scrollToStep_ = true;
  revealed_ = false;
  ended_ = false;
  for (const auto& lab : labs_.all()) lab->stop();
  setUpError_.clear();
  try {
    setUpStep(current(), labs_, state);
  } catch (const std::exception& e) {
    setUpError_ = e.what();  // a teacher's file was checked on loading; a bug if it shows
  }
  concealAnswers();
}

void Lessons::next(AppState& state) {
  if (!active_) {
    open(state);
  } else if (step_ + 1 < stepCount()) {
    go(step_ + 1, state);
  } else {
    ended_ = true;
    concealAnswers();
  }
}

void Lessons::previous(AppState& state) {
  if (!active_) {
    open(state);
  } else if (ended_) {
    go(stepCount() - 1, state);
  } else if (step_ > 0) {
    go(step_ - 1, state);
  }
}

void Lessons::reveal() {
  revealed_ = true;
  scrollToStep_ = true;  // the answer below the question comes into view
  concealAnswers();
}

// The index: every step by chapter; choosing one sets it up.
bool Lessons::drawIndex(AppState& state) {
  const std::string preview = ended_ ? std::string("end of the lessons")
                                     : "step " + std::to_string(step_ + 1) + " of " +
                                           std::to_string(stepCount()) + ": " + current().title;
  ImGui::SetNextItemWidth(-1.0f);
  bool chosen = false;
  if (ImGui::BeginCombo("##lesson index", preview.c_str())) {
    const std::string* chapter = nullptr;
    for (int i = 0; i < stepCount(); ++i) {
      const LessonStepSource& s = steps_[static_cast<std::size_t>(i)].step;
      if (!chapter || *chapter != s.chapter) {
        chapter = &s.chapter;
        ImGui::TextDisabled("%s", chapter->c_str());
      }
      const std::string label = std::to_string(i + 1) + ". " + s.title;
      if (ImGui::Selectable(label.c_str(), active_ && !ended_ && i == step_)) {
        go(i, state);
        chosen = true;
      }
    }
    ImGui::EndCombo();
  }
  return chosen;
}

std::string Lessons::prose(const Prose& prose, const AppState& state) const {
  try {
    return renderStepProse(current(), prose, stepLab(), state, labs_);
  } catch (const std::exception& e) {
    return std::string("(") + e.what() + ")";
  }
}

bool Lessons::draw(AppState& state, const ui::PanelStyle& style, bool& open) {
  bool changed = false;
  if (!ui::collapsingHeader("Lessons", &open, ImGuiTreeNodeFlags_DefaultOpen)) {
    if (!open) {
      close();
      changed = true;  // what was hidden shows again
    }
    return changed;
  }
  changed |= drawIndex(state);
  if (!active_) {
    ui::wrapped(ui::kDim, "Choose a step above, or start with this scene's first step.");
    if (ui::button("start (N)")) {
      this->open(state);
      changed = true;
    }
    return changed;
  }
  if (ended_) {
    ui::wrapped(ui::kAnswer, "End of the lessons: that was the last step of %d.", stepCount());
    if (ui::button("< back (B)")) {
      previous(state);
      changed = true;
    }
    return changed;
  }
  const Entry& entry = steps_[static_cast<std::size_t>(step_)];
  const LessonStepSource& s = entry.step;
  // A teacher's chapter and title can be long: both wrap at the sidebar's edge.
  ui::wrapped(ui::kDim, "%s, step %d of %d", s.chapter.c_str(), step_ + 1, stepCount());
  if (style.bigFont) ImGui::PushFont(style.bigFont);
  ui::wrapped("%s", s.title.c_str());
  if (style.bigFont) ImGui::PopFont();
  ui::wrapped(ui::kQuestion, "%s", prose(s.question.prose, state).c_str());
  const bool ownLab = entry.lab == &labs_.of(state.lab);
  if (!setUpError_.empty()) {
    ui::wrapped(ui::kFail, "This step could not be set up: %s", setUpError_.c_str());
  } else if (!ownLab) {
    ui::wrapped(ui::kFail, "This step is in the %s: press \"set up again\".", entry.lab->title());
  } else {
    if (!s.live.text.empty()) ui::wrapped(ui::kDim, "%s", prose(s.live.prose, state).c_str());
    for (const LessonActivity& a : entry.lab->lessonActivities()) {
      if (a.name == s.activity && a.controls) changed |= a.controls(state);
    }
  }
  ImGui::Separator();
  if (revealed_ && ownLab) {
    try {
      for (const AnswerText& p : renderAnswer(s, *entry.lab, state, labs_)) {
        ui::wrapped(p.warning ? ui::kFail : ui::kAnswer, "%s", p.text.c_str());
      }
    } catch (const std::exception& e) {
      ui::wrapped(ui::kFail, "The answer cannot be shown: %s", e.what());
    }
  } else if (ui::button("reveal the answer (Enter)")) {
    reveal();
    changed = true;  // the readouts it hid show from this frame on
  }
  ImGui::Separator();
  if (ui::button("< back (B)")) {
    previous(state);
    changed = true;
  }
  ui::sameLineIfFits(ui::buttonWidth("set up again"));
  if (ui::button("set up again")) {
    go(step_, state);
    changed = true;
  }
  const char* forward = step_ + 1 < stepCount() ? "next (N) >" : "finish (N) >";
  ui::sameLineIfFits(ui::buttonWidth(forward));
  if (ui::button(forward)) {
    next(state);
    changed = true;
  }
  if (scrollToStep_) {
    // A step just set up or revealed: the sidebar scrolls until the end of the step is in
    // view, with as much of the step and the readout above it as fits.
    ImGui::SetScrollHereY(1.0f);
    scrollToStep_ = false;
  }
  return changed;
}

}  // namespace gimbal::labs
