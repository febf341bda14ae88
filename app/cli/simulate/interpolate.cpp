#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "cli/simulate/commands.hpp"
#include "cli/simulate/inputs.hpp"
#include "cli/simulate/run_options.hpp"
#include "cli/simulate/samples.hpp"
#include "core/interpolation.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {
namespace {

// Samples are exact evaluations of closed forms; a million is far past any plot.
constexpr long kMaxSamples = 100000;
// Each path's length comes from at least this many Simpson intervals over the whole path.
constexpr long kLengthIntervals = 1024;

struct InterpolateOptions {
  std::vector<std::string> from;  // euler:SEQ A B C
  std::vector<std::string> to;
  long samples = 0;
  bool longWay = false;
  bool csv = false;
  bool json = false;
};

std::optional<double> degrees(const std::optional<double>& radians) {
  return radians ? std::optional<double>(rad2deg(*radians)) : std::nullopt;
}

EulerAttitude readEulerEnd(const std::string& option, const std::vector<std::string>& tokens) {
  if (!isEulerKind(tokens[0])) {
    throw UsageError(option + ": unknown kind " + quoteValue(tokens[0]) +
                     "; valid: euler:SEQ A B C");
  }
  return readEuler(option, tokens);
}

void runInterpolate(const InterpolateOptions& opt, CommandMode mode) {
  const EulerAttitude from = readEulerEnd("--from", opt.from);
  const EulerAttitude to = readEulerEnd("--to", opt.to);
  if (from.sequence.name() != to.sequence.name()) {
    throw UsageError("--from and --to must be in the same sequence (got " + from.sequence.name() +
                     " and " + to.sequence.name() + "): the Euler path mixes the angles of one");
  }
  if (opt.samples < 2 || opt.samples > kMaxSamples) {
    throw UsageError("--samples must be within [2, 100000], got " + std::to_string(opt.samples));
  }
  const InterpolationEnds ends{from.sequence, from.angles, to.angles, !opt.longWay};
  const EulerParams b = fromEuler(ends.sequence, ends.to);
  const long segments = opt.samples - 1;
  const int intervals =
      static_cast<int>(std::max(2L, (kLengthIntervals + segments - 1) / segments));

  if (mode == CommandMode::kCheckOnly) return;
  SampleWriter writer(opt.json);
  // None for nlerp from where its path is undefined on (core/interpolation.hpp).
  std::array<std::optional<double>, 3> length{0.0, 0.0, 0.0};
  for (long i = 0; i <= segments; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(segments);
    Row row;
    row.number("s", s);
    for (Interpolation m : kInterpolations) {
      row.vector<4>("q_" + std::string(toString(m)), interpolate(m, ends, s).toVector(), "1234");
    }
    for (Interpolation m : kInterpolations) {
      const auto k = static_cast<std::size_t>(m);
      if (i > 0 && length[k]) {
        const std::optional<double> step =
            pathLength(m, ends, static_cast<double>(i - 1) / segments, s, intervals);
        length[k] = step ? std::optional<double>(*length[k] + *step) : std::nullopt;
      }
      row.number("omega_" + std::string(toString(m)) + "_deg", degrees(angularSpeed(m, ends, s)));
      row.number("to_go_" + std::string(toString(m)) + "_deg",
                 rad2deg(angleBetween(interpolate(m, ends, s), b)));
      row.number("length_" + std::string(toString(m)) + "_deg", degrees(length[k]));
    }
    writer.write(row);
  }
  const QuaternionEnds q = quaternionEnds(ends);
  nlohmann::ordered_json lengths;
  for (Interpolation m : kInterpolations) {
    const std::optional<double> deg = degrees(length[static_cast<std::size_t>(m)]);
    lengths[std::string(toString(m))] = deg ? nlohmann::ordered_json(*deg) : nullptr;
  }
  writer.finish({{"shortest_deg", rad2deg(angleBetween(q.a, q.b))},
                 {"flipped", q.flipped},
                 {"length_deg", lengths}});
}

}  // namespace

void addInterpolateCommand(CLI::App* simulate, CommandMode mode) {
  auto opt = std::make_shared<InterpolateOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "interpolate", "From A to B three ways: linear in the Euler angles, slerp and nlerp.");
  cmd->add_option("--from", opt->from, "euler:SEQ A B C: attitude A, degrees")
      ->expected(4)
      ->required();
  cmd->add_option("--to", opt->to, "euler:SEQ A B C: attitude B, in the same SEQ")
      ->expected(4)
      ->required();
  cmd->add_option("--samples", opt->samples, "N: samples from s = 0 to 1, both ends included")
      ->required()
      ->check(wholeNumber<long>());
  cmd->add_flag("--long-way", opt->longWay,
                "do not flip q_B to q_A's hemisphere: slerp and nlerp may go the long way");
  addFormatOptions(cmd, opt->csv, opt->json);
  cmd->footer(R"(COLUMNS (CSV; JSON has the same names, vectors as arrays)
  s                       the path parameter, 0 at A to 1 at B
  q_euler_1..4            fromEuler of the linearly mixed angles (scalar last)
  q_slerp_1..4            slerp, a constant-rate turn about one axis
  q_nlerp_1..4            nlerp, the normalised straight line between the quaternions
  omega_*_deg             |ω| per unit of s, degrees (slerp's is constant: the angle it turns)
  to_go_*_deg             the angle from the path's attitude to B, degrees in [0, 180]
  length_*_deg            the angle turned so far, the integral of |ω|; the last row's is the
                          path's length
Where nlerp's straight line passes through the zero quaternion (q_B = -q_A, the long way
from an attitude to itself, at s = 0.5) it is undefined: its omega there and its length from
there on are empty cells (null in JSON).
JSON ends with "summary": {"shortest_deg", "flipped", "length_deg": {"euler", "slerp", "nlerp"}}.

EXAMPLE
  Near lock: 20° apart, yet the Euler angles differ by 180° in α and γ:
    gimbal-lab simulate interpolate --from euler:ZYX 30 80 20 --to euler:ZYX -150 80 -160 \
        --samples 5)");
  cmd->callback([opt, mode] { runInterpolate(*opt, mode); });
}

}  // namespace gimbal::cli::simulate
