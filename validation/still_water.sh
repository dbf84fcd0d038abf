#!/bin/sh
# Still-water acceptance run of the towing tank at the length: the Wigley hull at its
# equilibrium draft, zero tow speed, 1000 steps of 0.01 L/U on the 48 x 20 x 8 grid; buoyancy
# within 0.5 % of rho g V and |u| < 1e-4 sqrt(g L) on every step. Usage: validation/still_water.sh [build dir]
set -e
build=${1:-build}
cmake --build "$build" --target test_towing_tank -j2
SAILTANK_STILL_WATER_STEPS=${SAILTANK_STILL_WATER_STEPS:-1000} \
    "$build/tests/solver/tank/test_towing_tank" --gtest_filter=TowingTank.StillWaterStaysAtRest
