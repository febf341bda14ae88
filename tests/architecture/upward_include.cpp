// Compiled as a file of the scene room, which links only the rooms below it (core, text): the
// lab interface is a room above, so this include must not be found (docs/architecture.md).
#include "labs/lab.hpp"
