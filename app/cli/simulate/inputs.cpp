#include "cli/simulate/inputs.hpp"

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "rotation_input/rotation_input.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {

std::vector<double> parseNumbers(const std::vector<std::string>& texts) {
  std::vector<double> values;
  for (const std::string& text : texts) values.push_back(parseFiniteNumber(text));
  return values;
}

Eigen::Vector3d vector3(const std::vector<std::string>& texts) {
  const std::vector<double> v = parseNumbers(texts);
  return {v[0], v[1], v[2]};
}

EulerSequence readSequence(const std::string& name) {
  try {
    return rotation_input::parseSequence(name);
  } catch (const rotation_input::InputError& e) {
    throw UsageError(e.what());
  }
}

void checkAngles(const std::string& option, std::initializer_list<double> degrees) {
  try {
    for (double d : degrees) rotation_input::checkAngleDegrees(d);
  } catch (const rotation_input::InputError& e) {
    throw UsageError(option + ": every angle " + e.what());
  }
}

std::vector<std::string> kindNumbers(const std::string& option,
                                     const std::vector<std::string>& tokens, std::size_t count) {
  const std::vector<std::string> texts(tokens.begin() + 1, tokens.end());
  if (texts.size() != count) {
    throw UsageError(option + " " + tokens[0] + " takes " + std::to_string(count) +
                     " numbers, got " + std::to_string(texts.size()));
  }
  return texts;
}

EulerAttitude readEuler(const std::string& option, const std::vector<std::string>& tokens) {
  const EulerSequence seq = readSequence(tokens[0].substr(6));
  const Eigen::Vector3d degrees = vector3(kindNumbers(option, tokens, 3));
  checkAngles(option, {degrees[0], degrees[1], degrees[2]});
  return {seq, degrees * deg2rad(1.0)};
}

EulerParams readAttitude(const std::string& option, const std::vector<std::string>& tokens) {
  const std::string& kind = tokens[0];
  try {
    if (kind == "axis-angle") {
      const std::vector<double> v = parseNumbers(kindNumbers(option, tokens, 4));
      checkAngles(option, {v[3]});
      return rotation_input::readAxisAngle(Eigen::Vector3d(v[0], v[1], v[2]), deg2rad(v[3]));
    }
    if (kind == "quaternion") {
      const std::vector<double> v = parseNumbers(kindNumbers(option, tokens, 4));
      // Repaired without a warning: the run's rows show the quaternion it starts from.
      return rotation_input::readQuaternion(Eigen::Vector4d(v[0], v[1], v[2], v[3]),
                                            {false, " (within 0.01 of 1 it is normalised)"})
          .value;
    }
  } catch (const rotation_input::InputError& e) {
    throw UsageError(option + ": " + e.what());
  }
  if (isEulerKind(kind)) {
    const EulerAttitude e = readEuler(option, tokens);
    return fromEuler(e.sequence, e.angles);
  }
  throw UsageError(option + ": unknown kind " + quoteValue(kind) +
                   "; valid: axis-angle X Y Z DEG, quaternion E1 E2 E3 E4, euler:SEQ A B C");
}

std::string notFinite(double t) {
  return "the run stopped at t = " + numberText(t) +
         " s: its numbers are no longer finite (the step is unstable; try a shorter --step)";
}

std::vector<double> positiveNumbers(const std::string& option,
                                    const std::vector<std::string>& texts) {
  const std::vector<double> values = parseNumbers(texts);
  for (double v : values) {
    if (v <= 0.0) {
      std::string given;
      for (const std::string& text : texts) given += " " + quoteValue(text);
      throw UsageError(option + ": every value must be > 0, got" + given);
    }
  }
  return values;
}

}  // namespace gimbal::cli::simulate
