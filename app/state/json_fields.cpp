#include "state/json_fields.hpp"

#include <cmath>

#include "rotation_input/rotation_input.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"

namespace gimbal::json_fields {

Json parse(const std::string& text) {
  // The callback runs as each array or object opens, before its contents are read, so a
  // deep file is refused at the first level too many. (nlohmann's parser itself keeps its
  // own stack, but dump(), comparisons and the callers' code recurse.)
  const Json::parser_callback_t limitDepth = [](int depth, Json::parse_event_t event, Json&) {
    const bool opens =
        event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start;
    if (opens && depth >= kMaxDepth) {
      throw StateError("arrays and objects are nested deeper than " + std::to_string(kMaxDepth) +
                       " levels");
    }
    return true;
  };
  try {
    return Json::parse(text, limitDepth);
  } catch (const Json::exception& e) {
    throw StateError(messageOf(e));
  }
}

std::string messageOf(const Json::exception& e) {
  // nlohmann's message quotes what it read ("last read: '...'", "number overflow parsing
  // '1e999'"), which may be long; its "[json.exception.parse_error.101] " prefix is for
  // programmers.
  constexpr std::size_t kMaxBytes = 200;
  const std::string what = e.what();
  const std::size_t start = what.find("] ");
  return printable(start == std::string::npos ? what : what.substr(start + 2), kMaxBytes);
}

std::string describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::string:
      return quoteValue(value.get_ref<const std::string&>());
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Json::value_t::null:
      return "null";
    case Json::value_t::number_integer:
      return std::to_string(value.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return std::to_string(value.get<std::uint64_t>());
    case Json::value_t::number_float:
      return numberText(value.get<double>());
    default:
      return "a value";
  }
}

void checkAngle(double value, const std::string& where) {
  try {
    rotation_input::checkAngleDegrees(value);
  } catch (const rotation_input::InputError& e) {
    throw StateError(where + " " + e.what());
  }
}

void checkKeys(const Json& object, const std::string& where,
               const std::vector<std::string>& allowed) {
  if (!object.is_object()) throw StateError(where + " must be a JSON object");
  for (const auto& item : object.items()) {
    bool known = false;
    std::string list;
    for (const std::string& key : allowed) {
      known = known || item.key() == key;
      list += (list.empty() ? "" : ", ") + key;
    }
    if (!known) {
      throw StateError("unknown key " + quoteValue(item.key()) + " in " + where +
                       " (valid: " + list + ")");
    }
  }
}

double readNumber(const Json& value, const std::string& where) {
  if (!value.is_number()) throw StateError(where + " must be a number");
  return value.get<double>();
}

EulerSequence readSequence(const Json& value, const std::string& where) {
  if (!value.is_string()) throw StateError(where + " must be a string");
  try {
    return rotation_input::parseSequence(value.get<std::string>());
  } catch (const rotation_input::InputError& e) {
    throw StateError(e.what());
  }
}

void readIfPresent(const Json& object, const char* key, const std::string& where, double& out) {
  if (object.contains(key)) out = readNumber(object[key], where + "." + key);
}

void readIfPresent(const Json& object, const char* key, const std::string& where, bool& out) {
  if (!object.contains(key)) return;
  if (!object[key].is_boolean()) throw StateError(where + "." + key + " must be true or false");
  out = object[key].get<bool>();
}

}  // namespace gimbal::json_fields
