// A lesson's prose and conditions (docs/lessons.md): text with placeholders for readouts,
// "{name}", "{name:.2f}", "{at.e80.name:.2f}" (the readout in the step's named state "e80"),
// with "{{" and "}}" for braces; and a paragraph's condition, "name", "not name" or
// "name < 2".
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "labs/readout.hpp"

namespace gimbal::labs {

// A readout in the live state (`state` empty) or in one of the step's named states.
struct ReadoutRef {
  std::string state;
  std::string readout;
};

struct Placeholder {
  ReadoutRef ref;
  ReadoutFormat format;
  std::size_t offset = 0;  // of its '{' in the prose, for messages
};

// Prose cut at its placeholders: literal[0] placeholder[0] literal[1] ... literal[n]; no
// literal at all for none.
struct Prose {
  std::vector<std::string> literals;
  std::vector<Placeholder> placeholders;
};

// A parse error at a byte offset of the text.
struct ProseError {
  std::size_t offset;
  std::string message;
};

// Parses `text`; throws ProseError for a lone brace, an unclosed or empty placeholder, a
// name that is not a readout's form, or a format that is not [+][.N](f|e|g).
Prose parseProse(std::string_view text);
// The prose with each placeholder replaced by `value(placeholder)`.
std::string renderProse(const Prose& prose,
                        const std::function<std::string(const Placeholder&)>& value);

struct Condition {
  ReadoutRef ref;
  bool negated = false;  // "not name"
  std::string op;        // "<", "<=", ">", ">=", "==", "!="; empty: the readout holds
  double operand = 0.0;
};

// "name", "not name", "at.e80.name", "name >= 0.5"; throws ProseError (offset 0).
Condition parseCondition(std::string_view text);
bool conditionHolds(const Condition& condition, const ReadoutValue& value);

}  // namespace gimbal::labs
