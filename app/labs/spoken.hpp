// What the browser's page says aloud through its live region (aria-live): a lab's summary of
// the state in words, from its readouts, without what an open lesson question conceals.
#pragma once

#include <string>

#include "labs/lab.hpp"

namespace gimbal::labs {

// The lab's title and its spokenSummary() rendered for `state`, each clause with a concealed
// readout left out ("Gunner's mount: elevation 25.0°, azimuth 30.0°; 2 effective degrees of
// freedom; ..."); empty when the lab says nothing. Throws ProseError for a summary that does
// not parse, std::invalid_argument for one naming no readout of the lab.
std::string spokenSummary(const Lab& lab, const AppState& state);

}  // namespace gimbal::labs
