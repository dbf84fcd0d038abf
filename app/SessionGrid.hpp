#pragma once
// The grid size a session asks for: ni x nj x nk as given, or a cell count split in the
// proportions of the default O-O grid (60 x 25 x 30 = the paper's 45,000 control volumes).
#include "app/Session.hpp"

namespace sailtank {

GridDimensions sessionGridDimensions(const NumericsSpec& numerics);

}  // namespace sailtank
