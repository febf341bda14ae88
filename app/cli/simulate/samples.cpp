#include "cli/simulate/samples.hpp"

#include <charconv>

#include "cli/output.hpp"

namespace gimbal::cli::simulate {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string line;
  for (const std::string& item : items) line += (line.empty() ? "" : ",") + item;
  return line;
}

}  // namespace

std::string exactText(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

void SampleWriter::write(const Row& row) {
  if (json_) {
    print(first_ ? "{\"samples\":[\n" : ",\n");
    print(row.json().dump());
  } else {
    if (first_) print(joined(row.columns()) + '\n');
    print(joined(row.cells()) + '\n');
  }
  first_ = false;
}

void SampleWriter::finish(const nlohmann::ordered_json& summary) {
  if (!json_) return;
  print("\n]");
  if (!summary.is_null()) print(",\"summary\":" + summary.dump());
  print("}\n");
}

}  // namespace gimbal::cli::simulate
