// Reading the state file's JSON strictly: every value checked, every error one line that
// says where. Shared by the top-level document and each lab's section.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/euler.hpp"

namespace gimbal {

struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace json_fields {

using Json = nlohmann::json;

// The deepest nesting of arrays and objects a file may have: the state file needs 3
// ({"gunner": {"target": {...}}}), the layout 2.
inline constexpr int kMaxDepth = 8;
// The largest state or layout file read (README, Limits and hostile input).
inline constexpr std::size_t kMaxFileBytes = 1 << 20;

// Parses untrusted JSON text. Throws StateError with one line: nlohmann's message without
// its "[json.exception...]" prefix ("parse error at line L, column C: ..."), quoting at
// most a short prefix of what it read, or the nesting that is too deep. Never recurses
// with the input's depth.
Json parse(const std::string& text);

// nlohmann's message for a one-line error: without its "[json.exception...]" prefix, and
// printable.
std::string messageOf(const Json::exception& e);

// A value from the file for a message: a string quoted (at most a short prefix), anything
// else by its type ("an array"). Never the whole value.
std::string describe(const Json& value);

// Rejects keys outside `allowed`, naming the object they were found in.
void checkKeys(const Json& object, const std::string& where,
               const std::vector<std::string>& allowed);

double readNumber(const Json& value, const std::string& where);

// Throws StateError unless `value` is finite and within ±rotation_input::kMaxAngleDegrees.
void checkAngle(double value, const std::string& where);

// Reads an array of exactly out.size() numbers.
template <typename Vector>
void readVector(const Json& value, const std::string& where, Vector& out) {
  if (!value.is_array() || value.size() != static_cast<std::size_t>(out.size())) {
    throw StateError(where + " must be an array of " + std::to_string(out.size()) + " numbers");
  }
  for (int i = 0; i < out.size(); ++i) out[i] = readNumber(value[i], where);
}

// A sequence string ("ZYX", "xyz"), parsed; the error lists the valid ones.
EulerSequence readSequence(const Json& value, const std::string& where);
// The numbers of a vector as a JSON array, as readVector reads them back.
template <typename Vector>
Json toArray(const Vector& v) {
  Json a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// object[key] into `out` when present, else `out` keeps its value.
void readIfPresent(const Json& object, const char* key, const std::string& where, double& out);
void readIfPresent(const Json& object, const char* key, const std::string& where, bool& out);

}  // namespace json_fields
}  // namespace gimbal
