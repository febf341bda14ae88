// The `gimbal-lab convert` command line: the input is its arguments, one a line. Invariants:
// it never crashes, and ends either with output on stdout or with a CLI11 parse error or a
// UsageError (what main prints as one line, status 2) and nothing on stdout.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/convert.hpp"
#include "cli/errors.hpp"
#include "cli/output.hpp"
#include "fuzz_args.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = gimbal::fuzz::argumentsOf({"gimbal-lab", "convert"}, data, size);
  std::vector<char*> argv = gimbal::fuzz::argvOf(args);

  // The output is kept in cli/output's buffer; the warnings go to std::cerr.
  gimbal::cli::captureOutput();
  std::ostringstream err;
  std::streambuf* const oldErr = std::cerr.rdbuf(err.rdbuf());
  bool failed = false;
  {
    CLI::App app;
    app.require_subcommand(1);
    gimbal::cli::addConvertCommand(app);
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError&) {
      failed = true;  // includes --help, which prints only through main's app.exit()
    } catch (const gimbal::cli::UsageError& e) {
      failed = true;
      if (std::string(e.what()).empty()) std::abort();
    }
  }
  std::cerr.rdbuf(oldErr);
  if (failed == gimbal::cli::takeCapturedOutput().empty()) return 0;
  std::abort();  // output and an error, or neither
}
