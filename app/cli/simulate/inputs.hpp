// The numbers and attitudes `simulate`'s options take, read through the rotation-input
// module; each refusal is a UsageError naming the option.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal::cli::simulate {

std::vector<double> parseNumbers(const std::vector<std::string>& texts);
Eigen::Vector3d vector3(const std::vector<std::string>& texts);
EulerSequence readSequence(const std::string& name);
// UsageError "OPTION: every angle must be finite and within ±1e+06 degrees, got ..." unless
// each of `degrees` is (rotation_input::kMaxAngleDegrees).
void checkAngles(const std::string& option, std::initializer_list<double> degrees);

// The numbers after an option's KIND, which must be `count` of them.
std::vector<std::string> kindNumbers(const std::string& option,
                                     const std::vector<std::string>& tokens, std::size_t count);

inline bool isEulerKind(const std::string& kind) { return kind.rfind("euler:", 0) == 0; }

struct EulerAttitude {
  EulerSequence sequence;
  Eigen::Vector3d angles;  // radians, in the order written
};

// `euler:SEQ A B C`, degrees.
EulerAttitude readEuler(const std::string& option, const std::vector<std::string>& tokens);

// `axis-angle X Y Z DEG`, `quaternion E1 E2 E3 E4` (scalar last) or `euler:SEQ A B C`.
EulerParams readAttitude(const std::string& option, const std::vector<std::string>& tokens);

// The message that ends a run whose numbers stopped being finite at time t: a step the
// checks before the run let through and should not have.
std::string notFinite(double t);

// Numbers that must all be > 0 (moments of inertia, gains).
std::vector<double> positiveNumbers(const std::string& option,
                                    const std::vector<std::string>& texts);

}  // namespace gimbal::cli::simulate
