// The same place as upward_include.cpp, including a room below: this one compiles, so the
// other's failure is the layering's and not the probe's.
#include "core/euler.hpp"
#include "scene/scene.hpp"
