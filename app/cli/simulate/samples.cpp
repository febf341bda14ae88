#include "cli/simulate/samples.hpp"

#include <charconv>
#include <iostream>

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
    std::cout << (first_ ? "{\"samples\":[\n" : ",\n") << row.json().dump();
  } else {
    if (first_) std::cout << joined(row.columns()) << '\n';
    std::cout << joined(row.cells()) << '\n';
  }
  first_ = false;
}

void SampleWriter::finish(const nlohmann::ordered_json& summary) {
  if (!json_) return;
  std::cout << "\n]";
  if (!summary.is_null()) std::cout << ",\"summary\":" << summary.dump();
  std::cout << "}\n";
}

}  // namespace gimbal::cli::simulate
