// The error a lab's state section gives when read, for the labs' bad-value tests.
#pragma once

#include <string>

#include "labs/state_file.hpp"
#include "state/json_fields.hpp"

namespace gimbal::test {

// The one-line message of reading {"<lab>": <section>} over the defaults; "" if it reads.
inline std::string stateErrorOf(const std::string& lab, const std::string& section) {
  try {
    labs::stateFromJson("{\"" + lab + "\": " + section + "}", AppState{});
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gimbal::test
