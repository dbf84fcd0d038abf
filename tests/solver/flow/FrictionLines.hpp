#pragma once
// Flat-plate friction lines C_F(Re) that bracket a turbulent plate's computed friction (the
// ITTC-1957 line, a model-ship correlation line, is solver/core/Scales.hpp's ittc1957Cf).
#include <cmath>

namespace sailtank::flowtest {

// Hughes (1952): 0.066 / (log10 Re - 2.03)^2, the lower of the two.
inline double hughes1952(double re) { return 0.066 / std::pow(std::log10(re) - 2.03, 2); }

// Schoenherr (1932): 0.242 / sqrt(C_F) = log10(Re C_F), by bisection in log C_F.
inline double schoenherr(double re) {
    double lo = 1e-4, hi = 1e-1;  // 0.242/sqrt(C) - log10(Re C) decreases with C
    for (int it = 0; it < 100; ++it) {
        const double c = std::sqrt(lo * hi);
        if (0.242 / std::sqrt(c) > std::log10(re * c)) lo = c;
        else hi = c;
    }
    return std::sqrt(lo * hi);
}

}  // namespace sailtank::flowtest
