// The Euler sequence picker of the labs that take one (gimbal, rates, interpolate).
#pragma once

#include "core/euler.hpp"
#include "ui/widgets.hpp"

namespace gimbal::ui {

// The 12 sequences of the active kind by name ("ZYX", or "xyz" when extrinsic), and
// intrinsic or extrinsic: switching kind keeps the rotation of the angles `first` and
// `third` (as written) by reversing both (switchKind).
void sequencePicker(EulerSequence& sequence, double& first, double& third, Widgets& widgets);

}  // namespace gimbal::ui
