#include "labs/lesson_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "labs/state_file.hpp"
#include "lessons_data.hpp"
#include "state/presets.hpp"
#include "text/printable.hpp"

namespace gimbal::labs {

namespace {

class FileErrors {
 public:
  FileErrors(const std::string& file, std::vector<std::string>& errors)
      : file_(file), errors_(errors) {}
  // One line of printable text, whatever the file's keys and strings hold.
  void add(int line, const std::string& message) {
    errors_.push_back(printable(file_ + ":" + std::to_string(line) + ": " + message));
  }
  void add(const toml::node& node, const std::string& message) {
    add(static_cast<int>(node.source().begin.line), message);
  }

 private:
  const std::string& file_;
  std::vector<std::string>& errors_;
};

int lineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Keys of `table` outside `known` are errors: a typo must not pass silently.
void checkKeys(const toml::table& table, const std::set<std::string_view>& known,
               const std::string& where, FileErrors& errors) {
  for (auto&& [key, node] : table) {
    if (!known.count(key.str())) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      errors.add(
          static_cast<int>(key.source().begin.line),
          "unknown key \"" + std::string(key.str()) + "\" in " + where + " (keys: " + list + ")");
    }
  }
}

// The line the text of a string value starts on: a """ string's text starts on the next.
int textLine(const toml::node& node, std::string_view fileText) {
  const int line = lineOf(node);
  std::size_t start = 0;
  for (int l = 1; l < line && start != std::string_view::npos; ++l) {
    start = fileText.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos) return line;
  const std::string_view rest = fileText.substr(start, fileText.find('\n', start) - start);
  const bool opensBlock = rest.size() >= 3 && (rest.substr(rest.size() - 3) == "\"\"\"" ||
                                               rest.substr(rest.size() - 3) == "'''");
  return opensBlock && node.source().end.line > node.source().begin.line ? line + 1 : line;
}

// The line of byte `offset` of prose that starts on `line`.
int lineAt(const ProseSource& p, std::size_t offset) {
  return p.line +
         static_cast<int>(std::count(
             p.text.begin(),
             p.text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, p.text.size())), '\n'));
}

bool readProse(const toml::node& node, const char* key, std::string_view fileText, ProseSource& out,
               FileErrors& errors) {
  const auto* s = node.as_string();
  if (!s) {
    errors.add(node, std::string(key) + " must be a string");
    return false;
  }
  out.text = s->get();
  out.line = textLine(node, fileText);
  try {
    out.prose = parseProse(out.text);
  } catch (const ProseError& e) {
    errors.add(lineAt(out, e.offset), std::string(key) + ": " + e.message);
    return false;
  }
  return true;
}

std::string stringOf(const toml::node& node, const char* key, FileErrors& errors) {
  if (const auto* s = node.as_string()) return s->get();
  errors.add(node, std::string(key) + " must be a string");
  return {};
}

std::string jsonOf(const toml::table& table) {
  std::ostringstream json;
  json << toml::json_formatter{table};
  return json.str();
}

void readParagraph(const toml::node& node, std::string_view fileText, AnswerParagraph& p,
                   FileErrors& errors) {
  if (node.is_string()) {
    readProse(node, "answer", fileText, p.prose, errors);
    return;
  }
  const toml::table* t = node.as_table();
  if (!t) {
    errors.add(node, "an answer's paragraph is a string or { text = \"...\", when = \"...\" }");
    return;
  }
  checkKeys(*t, {"text", "when", "style"}, "an answer's paragraph", errors);
  if (const toml::node* text = t->get("text")) {
    readProse(*text, "text", fileText, p.prose, errors);
  } else {
    errors.add(node, "an answer's paragraph needs its text");
  }
  if (const toml::node* when = t->get("when")) {
    p.when = stringOf(*when, "when", errors);
    try {
      p.condition = parseCondition(p.when);
    } catch (const ProseError& e) {
      errors.add(*when, "when: " + e.message);
    }
  }
  if (const toml::node* style = t->get("style")) {
    const std::string value = stringOf(*style, "style", errors);
    if (value == "warning") {
      p.warning = true;
    } else if (value != "answer") {
      errors.add(*style, "style is \"answer\" or \"warning\", not \"" + value + "\"");
    }
  }
}

void readStep(const toml::table& t, const std::string& defaultLab, std::string_view fileText,
              LessonStepSource& step, FileErrors& errors) {
  checkKeys(t, {"title", "lab", "setup", "at", "activity", "question", "live", "answer", "conceal"},
            "a [[step]]", errors);
  step.lab = defaultLab;
  if (const toml::node* n = t.get("title")) step.title = stringOf(*n, "title", errors);
  if (step.title.empty()) errors.add(step.line, "a step needs its title");
  if (const toml::node* n = t.get("lab")) step.lab = stringOf(*n, "lab", errors);
  if (step.lab.empty()) errors.add(step.line, "a step needs its lab (or the file's lab = \"...\")");
  if (const toml::node* n = t.get("activity")) {
    step.activity = stringOf(*n, "activity", errors);
    step.activityLine = lineOf(*n);
  }
  if (const toml::node* n = t.get("setup")) {
    step.setupLine = lineOf(*n);
    if (const toml::table* setup = n->as_table()) {
      toml::table keys = *setup;
      if (const toml::node* preset = setup->get("preset")) {
        step.preset = stringOf(*preset, "preset", errors);
        keys.erase("preset");
      }
      step.setupJson = jsonOf(keys);
    } else {
      errors.add(*n, "setup must be a table of state-file keys ([step.setup])");
    }
  }
  if (const toml::node* n = t.get("at")) {
    if (const toml::table* at = n->as_table()) {
      for (auto&& [name, state] : *at) {
        const toml::table* keys = state.as_table();
        if (!keys) {
          errors.add(state,
                     "at." + std::string(name.str()) + " must be a table of state-file keys");
          continue;
        }
        step.at.push_back(
            {std::string(name.str()), jsonOf(*keys), static_cast<int>(name.source().begin.line)});
      }
    } else {
      errors.add(*n, "at must hold tables of named states ([step.at.NAME])");
    }
  }
  if (const toml::node* n = t.get("question")) {
    readProse(*n, "question", fileText, step.question, errors);
  } else {
    errors.add(step.line, "a step needs its question");
  }
  if (const toml::node* n = t.get("live")) readProse(*n, "live", fileText, step.live, errors);
  if (const toml::node* n = t.get("answer")) {
    if (const toml::array* paragraphs = n->as_array()) {
      for (const toml::node& p : *paragraphs) {
        step.answer.emplace_back();
        readParagraph(p, fileText, step.answer.back(), errors);
      }
    } else {
      step.answer.emplace_back();
      readParagraph(*n, fileText, step.answer.back(), errors);
    }
  }
  if (step.answer.empty()) errors.add(step.line, "a step needs its answer");
  if (const toml::node* n = t.get("conceal")) {
    step.concealLine = lineOf(*n);
    if (const toml::array* names = n->as_array()) {
      for (const toml::node& name : *names) {
        step.conceal.push_back(stringOf(name, "each of conceal", errors));
      }
    } else {
      errors.add(*n, "conceal must be a list of readouts: [\"name\", ...]");
    }
  }
}

// The LINE of a "FILE:LINE: message", for sorting a file's messages.
int lineOfMessage(const std::string& message) {
  const std::size_t colon = message.find(": ");
  const std::size_t before = message.rfind(':', colon - 1);
  return std::atoi(message.c_str() + before + 1);
}

const LessonActivity* findActivity(const std::vector<LessonActivity>& activities,
                                   const std::string& name) {
  for (const LessonActivity& a : activities) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string namesOf(const std::vector<Readout>& readouts) {
  std::string list;
  for (const Readout& r : readouts) list += (list.empty() ? "" : ", ") + r.name;
  return list;
}

}  // namespace

ParsedLessons parseLessonFile(std::string_view text, const std::string& file) {
  ParsedLessons parsed;
  parsed.chapter.file = file;
  FileErrors errors(file, parsed.errors);
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    errors.add(static_cast<int>(e.source().begin.line), std::string(e.description()));
    return parsed;
  }
  checkKeys(root, {"chapter", "lab", "step"}, "the file", errors);
  if (const toml::node* n = root.get("chapter")) {
    parsed.chapter.title = stringOf(*n, "chapter", errors);
  }
  if (parsed.chapter.title.empty()) errors.add(1, "the file needs its chapter = \"...\"");
  std::string lab;
  if (const toml::node* n = root.get("lab")) lab = stringOf(*n, "lab", errors);
  const toml::node* steps = root.get("step");
  const toml::array* list = steps ? steps->as_array() : nullptr;
  if (!list || list->empty()) {
    errors.add(steps ? lineOf(*steps) : 1, "the file needs its steps, each a [[step]]");
    return parsed;
  }
  for (const toml::node& node : *list) {
    LessonStepSource step;
    step.chapter = parsed.chapter.title;
    step.line = lineOf(node);
    const std::size_t before = parsed.errors.size();
    if (const toml::table* t = node.as_table()) {
      readStep(*t, lab, text, step, errors);
    } else {
      errors.add(node, "each step is a [[step]] table");
    }
    parsed.stepClean.push_back(parsed.errors.size() == before);
    parsed.chapter.steps.push_back(std::move(step));
  }
  return parsed;
}

void setUpStep(const LessonStepSource& step, Labs& labs, AppState& state) {
  Lab& lab = labs.of(step.lab);
  const AppState defaults;
  const nlohmann::json fresh = {{"scene", lab.name()}, {lab.name(), lab.writeSection(defaults)}};
  AppState s = stateFromJson(fresh.dump(), state, labs);
  if (!step.preset.empty()) {
    s = stateFromJson(presetJson(step.preset), s, labs);
    if (s.lab != lab.name()) {
      throw StateError("preset \"" + step.preset + "\" is a scene of the " + labName(s.lab) +
                       " lab, not the " + lab.name() + " lab");
    }
  }
  s = stateFromJson(step.setupJson, s, labs);
  if (s.lab != lab.name())
    throw StateError(std::string("the scene is the step's lab, ") + lab.name());
  s.camera.reset();
  validateState(s, labs);
  if (!step.activity.empty()) {
    const std::vector<LessonActivity> activities = lab.lessonActivities();
    if (const LessonActivity* a = findActivity(activities, step.activity); a && a->setUp) {
      a->setUp(s);
    }
  }
  state = std::move(s);
}

namespace {

// The values of one step's readouts in one live state, for one render: the lab's readouts
// built once, each named state applied once, however many placeholders name them.
class StepValues {
 public:
  StepValues(const LessonStepSource& step, const Lab& lab, const AppState& live, const Labs& labs)
      : step_(step), lab_(lab), live_(live), labs_(labs), readouts_(lab.readouts()) {}

  // The readout `ref`; throws std::invalid_argument naming what is unknown.
  ReadoutValue value(const ReadoutRef& ref) {
    const Readout* r = findReadout(readouts_, ref.readout);
    if (!r) {
      throw std::invalid_argument("the " + std::string(lab_.name()) + " lab has no readout \"" +
                                  ref.readout + "\" (its readouts: " + namesOf(readouts_) + ")");
    }
    return r->value(ref.state.empty() ? live_ : namedState(ref.state));
  }

  // The prose with every placeholder's value; throws std::invalid_argument as value() does,
  // or for a format that does not fit its value.
  std::string render(const Prose& prose) {
    return renderProse(prose, [this](const Placeholder& p) {
      const ReadoutValue v = value(p.ref);
      try {
        return formatReadout(v, p.format);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("\"" + p.ref.readout + "\" " + e.what());
      }
    });
  }

 private:
  const AppState& namedState(const std::string& name) {
    if (const auto found = named_.find(name); found != named_.end()) return found->second;
    const auto at = std::find_if(step_.at.begin(), step_.at.end(),
                                 [&](const NamedState& n) { return n.name == name; });
    if (at == step_.at.end()) {
      throw std::invalid_argument("the step has no state \"" + name + "\" ([step.at." + name +
                                  "])");
    }
    return named_.emplace(name, stateFromJson(at->json, live_, labs_)).first->second;
  }

  const LessonStepSource& step_;
  const Lab& lab_;
  const AppState& live_;
  const Labs& labs_;
  const std::vector<Readout> readouts_;
  std::map<std::string, AppState> named_;
};

}  // namespace

std::string renderStepProse(const LessonStepSource& step, const Prose& prose, const Lab& lab,
                            const AppState& live, const Labs& labs) {
  return StepValues(step, lab, live, labs).render(prose);
}

std::vector<AnswerText> renderAnswer(const LessonStepSource& step, const Lab& lab,
                                     const AppState& live, const Labs& labs) {
  StepValues values(step, lab, live, labs);
  std::vector<AnswerText> shown;
  for (const AnswerParagraph& p : step.answer) {
    if (p.when.empty() || conditionHolds(p.condition, values.value(p.condition.ref))) {
      shown.push_back({values.render(p.prose.prose), p.warning});
    }
  }
  return shown;
}

Readouts concealedFlags(const LessonStepSource& step, const Lab& lab) {
  const std::vector<Readout> readouts = lab.readouts();
  Readouts flags = 0;
  for (const std::string& name : step.conceal) {
    if (const Readout* r = findReadout(readouts, name)) flags |= r->drawnAs;
  }
  return flags;
}

std::vector<std::string> checkLessons(const LessonChapter& chapter, Labs& labs) {
  std::vector<std::string> list;
  FileErrors errors(chapter.file, list);
  for (const LessonStepSource& step : chapter.steps) {
    if (!labs.named(step.lab)) {
      errors.add(step.line, "no lab \"" + step.lab + "\" (the labs: " + labs.namesText() + ")");
      continue;
    }
    Lab* lab = &labs.of(step.lab);
    if (!step.activity.empty()) {
      const std::vector<LessonActivity> activities = lab->lessonActivities();
      if (!findActivity(activities, step.activity)) {
        std::string names;
        for (const LessonActivity& a : activities) names += (names.empty() ? "" : ", ") + a.name;
        errors.add(step.activityLine,
                   "the " + step.lab + " lab has no activity \"" + step.activity + "\"" +
                       (names.empty() ? " (it has none)" : " (its: " + names + ")"));
        continue;
      }
    }
    AppState state;
    try {
      setUpStep(step, labs, state);
    } catch (const std::exception& e) {
      errors.add(step.setupLine ? step.setupLine : step.line, std::string("setup: ") + e.what());
      continue;
    }
    bool statesValid = true;
    for (const NamedState& at : step.at) {
      try {
        validateState(stateFromJson(at.json, state, labs), labs);
      } catch (const std::exception& e) {
        errors.add(at.line, "at." + at.name + ": " + e.what());
        statesValid = false;
      }
    }
    if (!statesValid) continue;

    const std::vector<Readout> readouts = lab->readouts();
    for (const std::string& name : step.conceal) {
      const Readout* r = findReadout(readouts, name);
      if (!r) {
        errors.add(step.concealLine, "conceal: the " + step.lab + " lab has no readout \"" + name +
                                         "\" (its readouts: " + namesOf(readouts) + ")");
      } else if (r->drawnAs == 0) {
        errors.add(step.concealLine, "conceal: \"" + name +
                                         "\" is drawn nowhere a lesson can hide it, so it cannot "
                                         "be concealed");
      }
    }
    StepValues values(step, *lab, state, labs);
    const auto checkProse = [&](const ProseSource& p, const char* what, bool beforeReveal) {
      for (const Placeholder& placeholder : p.prose.placeholders) {
        if (beforeReveal && std::find(step.conceal.begin(), step.conceal.end(),
                                      placeholder.ref.readout) != step.conceal.end()) {
          errors.add(lineAt(p, placeholder.offset),
                     std::string(what) + " shows \"" + placeholder.ref.readout +
                         "\", which the step conceals until the answer is revealed");
        }
        try {
          formatReadout(values.value(placeholder.ref), placeholder.format);
        } catch (const std::invalid_argument& e) {
          errors.add(lineAt(p, placeholder.offset), std::string(what) + ": " + e.what());
        }
      }
    };
    checkProse(step.question, "the question", true);
    checkProse(step.live, "live", true);
    for (const AnswerParagraph& p : step.answer) {
      checkProse(p.prose, "the answer", false);
      if (p.when.empty()) continue;
      try {
        const ReadoutValue value = values.value(p.condition.ref);
        if (!p.condition.op.empty() && !std::holds_alternative<double>(value)) {
          errors.add(p.prose.line, "when: \"" + p.condition.ref.readout +
                                       "\" is not a number, so it has no " + p.condition.op);
        }
      } catch (const std::invalid_argument& e) {
        errors.add(p.prose.line, std::string("when: ") + e.what());
      }
    }
  }
  return list;
}

std::vector<LessonChapter> builtinLessons() {
  std::vector<const lessons_data::EmbeddedFile*> files;
  for (const lessons_data::EmbeddedFile& f : lessons_data::kFiles) files.push_back(&f);
  std::sort(files.begin(), files.end(),
            [](const auto* a, const auto* b) { return std::string(a->name) < b->name; });
  std::vector<LessonChapter> chapters;
  for (const auto* f : files) {
    ParsedLessons parsed = parseLessonFile(f->text, std::string("assets/lessons/") + f->name);
    // The shipped files are checked by tests and by `lessons check` in CI.
    if (!parsed.errors.empty()) throw std::logic_error(parsed.errors.front());
    chapters.push_back(std::move(parsed.chapter));
  }
  return chapters;
}

LessonChapter loadLessonFile(const std::string& path, Labs& labs) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LessonFileError(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LessonFileError(path + ": cannot read the file");
  return readLessonText(text.str(), path, labs);
}

LessonChapter readLessonText(const std::string& text, const std::string& file, Labs& labs) {
  ParsedLessons parsed = parseLessonFile(text, file);
  std::vector<std::string> errors = std::move(parsed.errors);
  // Every error at once: the steps that parsed are checked against the labs too.
  LessonChapter parsedSteps{parsed.chapter.file, parsed.chapter.title, {}};
  for (std::size_t i = 0; i < parsed.chapter.steps.size(); ++i) {
    if (parsed.stepClean[i]) parsedSteps.steps.push_back(parsed.chapter.steps[i]);
  }
  for (std::string& e : checkLessons(parsedSteps, labs)) errors.push_back(std::move(e));
  std::stable_sort(errors.begin(), errors.end(), [](const std::string& a, const std::string& b) {
    return lineOfMessage(a) < lineOfMessage(b);
  });
  if (!errors.empty()) {
    std::string message;
    for (const std::string& e : errors) message += (message.empty() ? "" : "\n") + e;
    throw LessonFileError(message);
  }
  return std::move(parsed.chapter);
}

}  // namespace gimbal::labs
