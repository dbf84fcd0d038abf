#include "app/SessionGrid.hpp"

#include <algorithm>
#include <cmath>

namespace sailtank {

GridDimensions sessionGridDimensions(const NumericsSpec& numerics) {
    if (const auto* d = std::get_if<GridDimensions>(&numerics.grid)) return *d;
    const int cells = std::get<GridCells>(numerics.grid).cells;
    // Scale each default count by the same factor so that ni nj nk is nearest the cell count.
    const double f = std::cbrt(cells / 45000.0);
    auto count = [f](int base) { return std::max(2, static_cast<int>(std::lround(base * f))); };
    return {count(60), count(25), count(30)};
}

}  // namespace sailtank
