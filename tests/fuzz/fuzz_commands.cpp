// The `simulate` and `snapshot` command lines: the input is the arguments after
// "gimbal-lab", one a line. The commands run in CommandMode::kCheckOnly: they read and check
// every input, then stop before the run, the render or any file written. Invariants: no
// crash, and either the inputs are accepted or the error is a CLI11 parse error or a
// UsageError that quotes no long argument whole (paths aside: a message names its file).
// main prints every message through printable(), which makes it one line.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/output.hpp"
#include "cli/simulate.hpp"
#include "cli/snapshot.hpp"
#include "fuzz_args.hpp"
#include "text/printable.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gimbal;
  std::vector<std::string> args = gimbal::fuzz::argumentsOf({"gimbal-lab"}, data, size);
  std::vector<char*> argv = gimbal::fuzz::argvOf(args);

  cli::captureOutput();
  CLI::App app;
  app.require_subcommand(1);
  cli::addSimulateCommand(app, cli::CommandMode::kCheckOnly);
  cli::addSnapshotCommand(app, cli::CommandMode::kCheckOnly);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
  } catch (const cli::UsageError& e) {
    const std::string message = e.what();
    if (message.empty()) std::abort();
    for (std::size_t i = 2; i < args.size(); ++i) {
      const std::string& option = args[i - 1];
      const bool path = option == "--state" || option == "-o" || option == "--output";
      if (!path && args[i].size() > 2 * kQuotedValueBytes &&
          message.find(args[i]) != std::string::npos) {
        std::abort();
      }
    }
  }
  // Nothing is printed in kCheckOnly mode.
  if (!cli::takeCapturedOutput().empty()) std::abort();
  return 0;
}
