// The state-file parser. Invariants: it never crashes nor throws anything but StateError;
// every error is one line of printable text without the input whole; every state it
// accepts passes labs::validateState and saves and loads back as the same file.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "labs/state_file.hpp"
#include "text/printable.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gimbal;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const AppState state = labs::stateFromJson(text, AppState{});
    labs::validateState(state);
    const std::string saved = labs::stateToJson(state);
    if (labs::stateToJson(labs::stateFromJson(saved, AppState{})) != saved) std::abort();
  } catch (const StateError& e) {
    const std::string message = e.what();
    if (message.empty() || printable(message) != message || message.size() > 1000) std::abort();
  }
  return 0;
}
