// The registry: one instance of every lab, in the order the scene picker, Tab and the
// lessons go through them. Adding a lab means its folder in app/labs/ and its line in
// registry.cpp (docs/architecture.md).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "labs/lab.hpp"

namespace gimbal::labs {

class Labs {
 public:
  // The labs of registry.cpp.
  Labs();
  // Those, and then `more` in the order given: labs from outside app/labs/, as
  // tests/labs/new_lab_test.cpp registers one.
  explicit Labs(std::vector<std::unique_ptr<Lab>> more);

  const std::vector<std::unique_ptr<Lab>>& all() const { return labs_; }
  // By a state's `lab`: the lab of that name, the first lab for an empty name. The name
  // must be a lab's (the state file reader checks it with named()).
  Lab& of(std::string_view name);
  const Lab& of(std::string_view name) const;
  // By the state file's name ("gunner"); null if there is no such lab.
  const Lab* named(std::string_view name) const;
  // "gunner, gimbal": for messages that list the valid names.
  std::string namesText() const;
  // The name of the lab after `name`'s, wrapping round (Tab).
  std::string after(std::string_view name) const;

 private:
  std::vector<std::unique_ptr<Lab>> labs_;
};

// The labs for what needs no running lab (the state file, validation, sweeps' parameters,
// snapshots): shared, and only read.
const Labs& registry();

}  // namespace gimbal::labs
