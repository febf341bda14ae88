// A lab's readouts: its public vocabulary, the numbers and words it shows of a state, each
// with a name that lesson files use in their prose ("{ring_rate_factor:.2f}",
// docs/lessons.md), a unit and a meaning. `gimbal-lab lessons readouts` lists them.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "state/state.hpp"

namespace gimbal::labs {

// The parts of a lab's view that a lesson can hide until its answer is revealed, as bit
// flags each lab defines for itself (gunner::kDofReadout, ...): the panel rows, scene labels
// and plots that show a readout.
using Readouts = unsigned;

// A number (NaN when it is undefined there, ±∞ when it is unbounded), a vector or matrix of
// numbers, or words.
using ReadoutValue = std::variant<double, Eigen::MatrixXd, std::string>;
inline constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

struct Readout {
  std::string name;     // "ring_rate_factor": lower case, digits and '_'
  std::string unit;     // "°/s"; empty for a pure number
  std::string meaning;  // one line: "the ring rate per sideways aim rate, 1/cos e"
  // Where the lab draws it, as the flag that hides those places; 0 for a readout drawn
  // nowhere a lesson could hide it, which a lesson may therefore not conceal.
  Readouts drawnAs = 0;
  std::function<ReadoutValue(const AppState&)> value;
};

// A placeholder's format, "{name:SPEC}": [+][.N](f|e|g), as printf takes them; without one a
// number prints with 6 significant digits.
struct ReadoutFormat {
  bool sign = false;   // '+': a sign on positive numbers too
  int precision = -1;  // digits after the point (f, e) or significant (g); -1: the default
  char type = 'g';
  // The spec as written, for messages.
  std::string text;
};

// The format of `spec` (what follows the ':'; empty for none), or nothing when it is not one.
std::optional<ReadoutFormat> parseReadoutFormat(std::string_view spec);

// `value` as a lesson prints it: numbers in `format` without a negative zero, NaN as
// "undefined", ∞ as "∞"; a column or row as "(a, b, c)", a matrix as "[a b c; d e f]"; words
// as they are. Throws std::invalid_argument for a format on words.
std::string formatReadout(const ReadoutValue& value, const ReadoutFormat& format);

// Whether a lesson's `when = "name"` holds: a finite number other than 0, or words.
bool readoutHolds(const ReadoutValue& value);

// The readout of `readouts` with this name, or null.
const Readout* findReadout(const std::vector<Readout>& readouts, std::string_view name);

}  // namespace gimbal::labs
