#include "labs/timed_lab.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace gimbal::labs {

std::vector<LabKey> timeStepKeys(double& (*time)(AppState&), double (*end)(const AppState&),
                                 double seconds) {
  // LabKey holds a pointer to its description: the texts live as long as the program.
  static std::set<std::string> descriptions;
  const auto key = [&](int code, const char* name, double step) {
    char text[48];
    std::snprintf(text, sizeof text, "the time shown, %s%g s", step < 0 ? "−" : "+",
                  std::abs(step));
    const char* description = descriptions.insert(text).first->c_str();
    return LabKey{code,
                  false,
                  name,
                  description,
                  [=](AppState& s) { time(s) = std::clamp(time(s) + step, 0.0, end(s)); },
                  true};
  };
  return {key(',', ",", -seconds), key('.', ".", seconds)};
}

}  // namespace gimbal::labs
