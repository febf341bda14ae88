// `gimbal-lab lessons`: lesson files (docs/lessons.md) checked, printed as a worksheet or an
// answer key, and the labs' readouts a lesson file can use.
#pragma once

namespace CLI {
class App;
}

namespace gimbal::cli {

void addLessonsCommand(CLI::App& app);

}  // namespace gimbal::cli
