// How a command's callback ends once it has read and checked its inputs.
#pragma once

namespace gimbal::cli {

enum class CommandMode {
  kRun,        // runs: what main asks for
  kCheckOnly,  // stops there, writing nothing: fuzz_commands tries the parsers without the
               // runs' cost
};

}  // namespace gimbal::cli
