#include "labs/gunner/gunner_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/euler.hpp"
#include "labs/gunner/gunner_scene.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "text/number_text.hpp"

namespace gimbal::labs::gunner {

using namespace gimbal::ui;

void drawReadout(const GunnerState& state, const GunnerMount& mount, const PanelStyle& style,
                 Readouts hidden) {
  // Near the zenith e gets the digits that keep it from reading as 90°.
  const double fromZenith = 90.0 - std::abs(state.elevationDeg);
  const int eDigits = fromZenith > 0.0 && fromZenith < 1.0 ? decimalsApart(fromZenith, 3) : 1;
  wrapped("azimuth a = %.1f°    elevation e = %.*f°", state.azimuthDeg, eDigits,
          state.elevationDeg);
  const Eigen::Vector3d d = mount.lineOfSight();
  wrapped(kDim, "line of sight d = (%.3f, %.3f, %.3f)", printable(d.x(), 3), printable(d.y(), 3),
          printable(d.z(), 3));
  ImGui::Separator();

  const int dof = mount.effectiveDof();
  const Eigen::Vector2d sigma = mount.singularValues();
  // σ2 = cos e, the targeting ease and the rate factor 1/cos e each give the others away.
  const bool numbersHidden = hidden & (kDofReadout | kRateFactor);
  if (hidden & kDofReadout) {
    hiddenUntilRevealed("the effective DOF and the singular values");
  } else {
    wrapped("Effective DOF");
    const bool nearlyOne = dof == 2 && sigma[1] < kNearlyOneDof;
    const char* shown = nearlyOne ? "2 (nearly 1)" : dof == 2 ? "2" : "1";
    ui::sameLineIfFits(ui::bigTextWidth(style, shown));
    bigText(style, dof < 2 ? kBad : nearlyOne ? kWarn : kGood, shown);
    if (!numbersHidden) {
      wrapped("singular values of J:  σ1 = %.3f   σ2 = %.*f", sigma[0], cosDecimals(mount),
              sigma[1]);
    }
  }
  const double factor = mount.azimuthRateFactor();
  if (numbersHidden) {
    hiddenUntilRevealed("the ring rate per sideways aim rate");
  } else if (std::isfinite(factor)) {
    wrapped("ring rate per sideways aim rate: ×%.2f", factor);
  } else {
    wrapped(kBad, "ring rate per sideways aim rate: unbounded");
  }

  // Targeting ease is σ2 = cos e: green when sideways aim is as easy as up-down, red at
  // the zenith where it is lost.
  if (numbersHidden) {
    hiddenUntilRevealed("the targeting ease");
    return;
  }
  const auto ease = static_cast<float>(sigma[1]);
  wrapped("targeting ease (cos e)");
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, mix(kBad, kGood, ease));
  char easeText[16];
  std::snprintf(easeText, sizeof easeText, "%.*f %%",
                dof == 2 ? decimalsApart(100.0 * sigma[1], 0) : 0, 100.0 * ease);
  ImGui::ProgressBar(ease, ImVec2(std::min(360 * uiUnit(), ui::roomLeft()), 0), easeText);
  ImGui::PopStyleColor();
  if (dof < 2 && !(hidden & kDofReadout)) {
    wrapped(kBad, "lost: the direction across the azimuth plane;");
    wrapped(kBad, "turning the ring only spins the gun about d");
  }
}

void drawControls(GunnerState& state, Widgets& widgets) {
  widgets.angle("azimuth a", "azimuth", state.azimuthDeg, -180.0, 180.0);
  widgets.angle("elevation e", "elevation", state.elevationDeg, -90.0, 90.0, true);
  widgets.snaps("e", state.elevationDeg, {0, 25, 80, 90});
  widgets.checkbox("enemy plane", state.target.show);
}

}  // namespace gimbal::labs::gunner
