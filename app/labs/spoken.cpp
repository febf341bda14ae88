#include "labs/spoken.hpp"

#include <stdexcept>
#include <string_view>

#include "labs/lesson_prose.hpp"

namespace gimbal::labs {

std::string spokenSummary(const Lab& lab, const AppState& state) {
  const std::string_view summary = lab.spokenSummary();
  if (summary.empty()) return "";
  const std::vector<Readout> readouts = lab.readouts();
  std::string said;
  for (std::size_t start = 0; start <= summary.size();) {
    std::size_t end = summary.find("; ", start);
    if (end == std::string_view::npos) end = summary.size();
    const Prose clause = parseProse(summary.substr(start, end - start));
    start = end + 2;
    bool concealed = false;
    for (const Placeholder& p : clause.placeholders) {
      const Readout* readout = findReadout(readouts, p.ref.readout);
      if (!readout || !p.ref.state.empty()) {
        throw std::invalid_argument(lab.name() + std::string("'s summary: no live readout ") +
                                    p.ref.readout);
      }
      concealed |= (readout->drawnAs & lab.concealed()) != 0;
    }
    if (concealed) continue;
    said += (said.empty() ? "" : "; ") + renderProse(clause, [&](const Placeholder& p) {
              return formatReadout(findReadout(readouts, p.ref.readout)->value(state), p.format);
            });
  }
  return said.empty() ? "" : std::string(lab.title()) + ": " + said;
}

}  // namespace gimbal::labs
