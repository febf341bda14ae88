// The samples `simulate` prints: one Row as CSV cells and as a JSON object at once, and the
// writer that streams them as CSV or as {"samples": [...], "summary": {...}}.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gimbal::cli::simulate {

// The shortest text that reads back as the same double, so that tests can compare with the
// library bit for bit (to_chars: fast enough for millions of cells).
std::string exactText(double v);

// One sample as CSV cells and as a JSON object at once, so that both forms hold the same
// quantities under the same names. A vector `name` becomes the CSV columns name_<suffix>,
// one per character of `suffixes`, and one JSON array.
class Row {
 public:
  void number(const std::string& name, double v) {
    columns_.push_back(name);
    cells_.push_back(exactText(v));
    json_[name] = v;
  }
  // An absent number is an empty cell in CSV and null in JSON.
  void number(const std::string& name, const std::optional<double>& v) {
    columns_.push_back(name);
    cells_.push_back(v ? exactText(*v) : "");
    json_[name] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  }
  void flag(const std::string& name, bool v) {
    columns_.push_back(name);
    cells_.push_back(v ? "1" : "0");
    json_[name] = v;
  }
  // An absent vector is empty cells in CSV and null in JSON.
  template <int N>
  void vector(const std::string& name, const std::optional<Eigen::Matrix<double, N, 1>>& v,
              const char (&suffixes)[N + 1], double scale = 1.0) {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (int i = 0; i < N; ++i) {
      columns_.push_back(name + "_" + suffixes[i]);
      cells_.push_back(v ? exactText(scale * (*v)[i]) : "");
      if (v) array.push_back(scale * (*v)[i]);
    }
    json_[name] = v ? array : nlohmann::ordered_json(nullptr);
  }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& cells() const { return cells_; }
  const nlohmann::ordered_json& json() const { return json_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::string> cells_;
  nlohmann::ordered_json json_ = nlohmann::ordered_json::object();
};

// Writes rows as they come, so that a long run needs no memory for its samples: CSV with a
// header row, or {"samples": [...], "summary": {...}} with one sample a line.
class SampleWriter {
 public:
  explicit SampleWriter(bool json) : json_(json) {}

  void write(const Row& row);
  // CSV has no place for a summary; JSON puts it beside the samples.
  void finish(const nlohmann::ordered_json& summary = nullptr);

 private:
  bool json_;
  bool first_ = true;
};

}  // namespace gimbal::cli::simulate
