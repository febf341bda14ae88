// Numbers printed for people: in messages and in `convert`'s tables.
#pragma once

#include <string>

namespace gimbal {

// Fixed 7 decimals, −0 printed as 0.
std::string formatNumber(double value);
// A deviation or norm in a message: formatNumber, except that a magnitude below 1e-6 (which
// 7 decimals would show as 0.0000000) or of 1e6 and more is shown in scientific notation.
std::string formatMeasure(double value);
// The decimals that keep a value `distance` away from a special one (90°, a lock, zero)
// from printing as that value: at least `least`, at most 10.
int decimalsApart(double distance, int least);

}  // namespace gimbal
