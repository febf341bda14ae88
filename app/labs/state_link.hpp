// The browser page's URL fragment, which holds the scene a link opens:
//   #preset=gunner-80          a preset (assets/presets/)
//   #state=<base64url JSON>    a state file's JSON, URL-safe base64 without padding
// and, after an '&' (or alone), the lesson file the page loads from its own site:
//   #preset=gunner-80&lessons=my-lessons.toml
// Pure text, so it is tested on the desktop (tests/state/state_link_test.cpp).
#pragma once

#include <optional>
#include <string>

#include "state/state.hpp"

namespace gimbal::labs {

// A fragment's two parts: the scene's ("preset=..." or "state=..."; empty for none) and the
// lesson file's URL ("my-lessons.toml" of "lessons=my-lessons.toml"; empty for none).
struct FragmentParts {
  std::string scene;
  std::string lessons;
};
FragmentParts splitFragment(const std::string& fragment);

// "state=..." for the state's JSON (stateToJson), ready to follow a '#'.
std::string stateFragment(const AppState& state);

// The state a fragment (with or without its '#') asks for, applied on `base`; none for an
// empty fragment. Throws StateError (or PresetError) with a one-line message for anything
// else: an unknown key or preset, bad base64, bad JSON, a state out of its limits.
std::optional<AppState> stateFromFragment(const std::string& fragment, const AppState& base);

// RFC 4648 §5, the URL- and filename-safe alphabet, without '=' padding. decodeBase64Url
// returns none for a character outside the alphabet or an impossible length.
std::string encodeBase64Url(const std::string& bytes);
std::optional<std::string> decodeBase64Url(const std::string& text);

}  // namespace gimbal::labs
