// Numbers printed for people: in messages and in `convert`'s tables.
#pragma once

#include <string>

namespace gimbal {

// The fewest digits that read back as the same double: fixed from 10⁻⁴ to below 10⁶
// ("0.0001", "300000", "30.0000000001"), scientific beyond ("1e-05", "1e+06", "1e+300").
// For messages, which must show why a value is refused.
std::string numberText(double value);
// Fixed 7 decimals, −0 printed as 0.
std::string formatNumber(double value);
// A deviation or norm in a message: formatNumber, except that a magnitude below 1e-6 (which
// 7 decimals would show as 0.0000000) or of 1e6 and more is shown in scientific notation.
std::string formatMeasure(double value);
// The decimals that keep a value `distance` away from a special one (90°, a lock, zero)
// from printing as that value: at least `least`, at most 10.
int decimalsApart(double distance, int least);

}  // namespace gimbal
