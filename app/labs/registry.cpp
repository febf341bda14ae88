#include "labs/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "labs/control/control_lab.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gunner/gunner_lab.hpp"
#include "labs/interpolate/interpolate_lab.hpp"
#include "labs/platform/platform_lab.hpp"
#include "labs/rates/rates_lab.hpp"

namespace gimbal::labs {

Labs::Labs() {
  // The labs, in order: one line each.
  labs_.push_back(std::make_unique<gunner::GunnerLab>());
  labs_.push_back(std::make_unique<gimbal_lab::GimbalLab>());
  labs_.push_back(std::make_unique<rates::RatesLab>());
  labs_.push_back(std::make_unique<control::ControlLab>());
  labs_.push_back(std::make_unique<interpolate::InterpolateLab>());
  labs_.push_back(std::make_unique<platform::PlatformLab>());
}

Labs::Labs(std::vector<std::unique_ptr<Lab>> more) : Labs() {
  for (auto& lab : more) labs_.push_back(std::move(lab));
}

Lab& Labs::of(std::string_view name) {
  if (name.empty()) return *labs_.front();
  const auto at = std::find_if(labs_.begin(), labs_.end(),
                               [name](const auto& lab) { return lab->name() == name; });
  if (at == labs_.end()) throw std::logic_error("no lab named " + std::string(name));
  return **at;
}

const Lab& Labs::of(std::string_view name) const { return const_cast<Labs&>(*this).of(name); }

const Lab* Labs::named(std::string_view name) const {
  for (const auto& lab : labs_) {
    if (lab->name() == name) return lab.get();
  }
  return nullptr;
}

std::string Labs::namesText() const {
  std::string text;
  for (const auto& lab : labs_) text += (text.empty() ? "" : ", ") + std::string(lab->name());
  return text;
}

std::string Labs::after(std::string_view name) const {
  const Lab* current = &of(name);
  for (std::size_t i = 0; i < labs_.size(); ++i) {
    if (labs_[i].get() == current) return labs_[(i + 1) % labs_.size()]->name();
  }
  return std::string(name);
}

const Labs& registry() {
  static const Labs labs;
  return labs;
}

}  // namespace gimbal::labs
