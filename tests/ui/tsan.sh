#!/bin/sh
# ThreadSanitizer run of the GUI tests that exercise the worker thread (docs/testing.md):
# the run controller, the desktop's yacht run and the main window's tests under Xvfb. Not part of the
# ctest suite: the instrumented build and run take several minutes on two cores.
#   tests/ui/tsan.sh [BUILD_DIR]      (default: build-tsan next to the sources)
# A report stops the run (halt_on_error=1) with exit status 66; 0 means all three ran clean.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-tsan}
jobs=${SAILTANK_JOBS:-2}

cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="-fsanitize=thread" -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DSAILTANK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$jobs" \
  --target test_ui_run test_ui_yacht_simulation test_ui_main_window test_ui_window_runs

# libgomp is not instrumented: its thread hand-offs are invisible to TSan and every OpenMP loop
# of the solver would be reported. One OpenMP thread leaves the worker thread and the GUI thread,
# the ones under test. The suppressions are third-party noise only, each explained in the file.
# detect_deadlocks=0: TSan's lock-order checker aborts (a CHECK in sanitizer_deadlock_detector.h)
# when a thread holds more than 64 mutexes, as Mesa's GL context does; races are still detected.
export OMP_NUM_THREADS=1
export TSAN_OPTIONS="halt_on_error=1 detect_deadlocks=0 suppressions=$src/tests/ui/tsan.supp"
export QT_QPA_PLATFORM=xcb

echo "== test_ui_run"
"$build/tests/ui/test_ui_run"
# Of the yacht run's tests only this one has a worker thread; the others step on the test's
# own thread (and take minutes under TSan).
echo "== test_ui_yacht_simulation"
"$build/tests/ui/test_ui_yacht_simulation" --gtest_filter='YachtSimulation.OnTheWorkerThread*'
echo "== test_ui_main_window (Xvfb)"
"$src/tests/ui/run_under_xvfb.sh" "$build/tests/ui/test_ui_main_window"
echo "== test_ui_window_runs (Xvfb)"
"$src/tests/ui/run_under_xvfb.sh" "$build/tests/ui/test_ui_window_runs"
echo "tsan: all clean"
