// The interpolation lab's lesson vocabulary: its readouts of the three paths from A to B (how
// far each turns, how even its rate is) and of the ends (q_A·q_B, the shortest turn). The
// steps themselves are assets/lessons/07-interpolation.toml.
#include "labs/interpolate/interpolate_lab.hpp"
#include "labs/interpolate/interpolate_panel.hpp"
#include "labs/interpolate/interpolate_state.hpp"

namespace gimbal::labs::interpolate {

std::vector<Readout> InterpolateLab::readouts() const {
  // A readout of the state's run.
  const auto of = [this](std::string name, const char* unit, std::string meaning, Readouts drawnAs,
                         std::function<ReadoutValue(const InterpolationRun&)> f) {
    return Readout{
        std::move(name), unit, std::move(meaning), drawnAs,
        [this, f](const AppState& s) { return f(*runOf(s.section<InterpolateState>())); }};
  };
  std::vector<Readout> list = {
      of("shortest_turn", "°", "how far apart A and B are: the shortest turn between them", kTurns,
         [](const InterpolationRun& r) { return r.shortestDeg(); }),
      of("ends_dot", "", "q_A·q_B: negative when q_B is on the far side of the sphere", 0,
         [](const InterpolationRun& r) { return r.endsDot(); }),
      of("slerp_turn", "°", "how far slerp turns from q_A to q_B as given (flipped or not)", kTurns,
         [](const InterpolationRun& r) { return rad2deg(r.slerpTurn().angle); }),
  };
  const struct {
    Interpolation method;
    const char* key;
  } methods[] = {{Interpolation::EulerLinear, "euler"},
                 {Interpolation::Slerp, "slerp"},
                 {Interpolation::Nlerp, "nlerp"}};
  for (const auto& m : methods) {
    const Interpolation method = m.method;
    list.push_back(of(std::string(m.key) + "_length", "°",
                      std::string("how far the ") + methodName(method) +
                          " path turns the body in all (undefined when it passes through 0)",
                      kTurns, [method](const InterpolationRun& r) {
                        const PathSeries& p = r.path(method);
                        return p.lengthDeg ? *p.lengthDeg : kUndefined;
                      }));
    list.push_back(of(std::string(m.key) + "_rate_ratio", "",
                      std::string("the ") + methodName(method) +
                          " path's largest |ω| over its mean: 1 for a constant rate",
                      0, [method](const InterpolationRun& r) {
                        const PathSeries& p = r.path(method);
                        return p.lengthDeg ? p.maxSpeedDeg / p.meanSpeedDeg : kUndefined;
                      }));
  }
  return list;
}

}  // namespace gimbal::labs::interpolate
