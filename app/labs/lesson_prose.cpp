#include "labs/lesson_prose.hpp"

#include <cmath>
#include <cstdlib>

namespace gimbal::labs {

namespace {

bool nameChar(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }

bool isName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!nameChar(c)) return false;
  }
  return true;
}

// "name" or "at.STATE.name".
ReadoutRef parseRef(std::string_view path, std::size_t offset) {
  ReadoutRef ref;
  if (path.substr(0, 3) == "at.") {
    const std::size_t dot = path.find('.', 3);
    if (dot == std::string_view::npos) {
      throw ProseError{offset, "\"" + std::string(path) + "\" needs at.STATE.READOUT"};
    }
    ref.state = std::string(path.substr(3, dot - 3));
    path = path.substr(dot + 1);
    if (!isName(ref.state)) {
      throw ProseError{offset, "\"" + ref.state + "\" is not a state's name (a-z, 0-9, _)"};
    }
  }
  if (!isName(path)) {
    throw ProseError{offset, "\"" + std::string(path) + "\" is not a readout's name (a-z, 0-9, _)"};
  }
  ref.readout = std::string(path);
  return ref;
}

}  // namespace

Prose parseProse(std::string_view text) {
  Prose prose;
  std::string literal;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '}') {
      if (i + 1 < text.size() && text[i + 1] == '}') {
        literal += '}';
        ++i;
        continue;
      }
      throw ProseError{i, "a lone '}': write \"}}\" for a brace"};
    }
    if (c != '{') {
      literal += c;
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '{') {
      literal += '{';
      ++i;
      continue;
    }
    const std::size_t close = text.find('}', i);
    const std::size_t nextOpen = text.find('{', i + 1);
    if (close == std::string_view::npos || nextOpen < close) {
      throw ProseError{i, "a '{' without its '}': write \"{{\" for a brace"};
    }
    const std::string_view inside = text.substr(i + 1, close - i - 1);
    const std::size_t colon = inside.find(':');
    Placeholder p;
    p.offset = i;
    p.ref = parseRef(inside.substr(0, colon), i);
    const std::string_view spec =
        colon == std::string_view::npos ? std::string_view() : inside.substr(colon + 1);
    const std::optional<ReadoutFormat> format = parseReadoutFormat(spec);
    if (!format || (colon != std::string_view::npos && spec.empty())) {
      throw ProseError{i, "\"" + std::string(spec) + "\" is not a format: [+][.N](f|e|g), as .2f"};
    }
    p.format = *format;
    prose.literals.push_back(std::move(literal));
    literal.clear();
    prose.placeholders.push_back(std::move(p));
    i = close;
  }
  prose.literals.push_back(std::move(literal));
  return prose;
}

std::string renderProse(const Prose& prose,
                        const std::function<std::string(const Placeholder&)>& value) {
  if (prose.literals.empty()) return "";  // no prose at all (a step without a live line)
  std::string text = prose.literals.front();
  for (std::size_t i = 0; i < prose.placeholders.size(); ++i) {
    text += value(prose.placeholders[i]) + prose.literals[i + 1];
  }
  return text;
}

Condition parseCondition(std::string_view text) {
  Condition c;
  const auto trim = [](std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
  };
  text = trim(text);
  if (text.substr(0, 4) == "not ") {
    c.negated = true;
    text = trim(text.substr(4));
  }
  const std::size_t op = text.find_first_of("<>=!");
  if (op == std::string_view::npos) {
    c.ref = parseRef(text, 0);
    return c;
  }
  if (c.negated)
    throw ProseError{0, "\"not\" goes with a name alone: write the opposite comparison"};
  c.ref = parseRef(trim(text.substr(0, op)), 0);
  const bool twoChars = op + 1 < text.size() && text[op + 1] == '=';
  c.op = std::string(text.substr(op, twoChars ? 2 : 1));
  if (c.op == "=" || c.op == "!") {
    throw ProseError{0, "\"" + c.op + "\" is not a comparison: <, <=, >, >=, == or !="};
  }
  const std::string operand(trim(text.substr(op + c.op.size())));
  char* end = nullptr;
  c.operand = std::strtod(operand.c_str(), &end);
  if (operand.empty() || *end != '\0' || !std::isfinite(c.operand)) {
    throw ProseError{0, "\"" + operand + "\" is not a number to compare with"};
  }
  return c;
}

bool conditionHolds(const Condition& c, const ReadoutValue& value) {
  if (c.op.empty()) return readoutHolds(value) != c.negated;
  const double* x = std::get_if<double>(&value);
  if (!x || std::isnan(*x)) return false;  // an undefined value is not < 2, nor ≥ 2
  if (c.op == "<") return *x < c.operand;
  if (c.op == "<=") return *x <= c.operand;
  if (c.op == ">") return *x > c.operand;
  if (c.op == ">=") return *x >= c.operand;
  if (c.op == "==") return *x == c.operand;
  return *x != c.operand;
}

}  // namespace gimbal::labs
