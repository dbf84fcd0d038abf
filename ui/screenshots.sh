#!/bin/sh
# Pictures of the real application for the README, into docs/images/:
#   gui-*.png     the desktop window under Xvfb (sailtank SESSION --screenshot FILE ...)
#   render-*.png  the headless renderer (sailtank-render, no display at all)
# usage: ui/screenshots.sh [BUILD_DIR]      (BUILD_DIR defaults to ./build; needs the targets
#        sailtank and sailtank-render, built with -DSAILTANK_BUILD_UI=ON)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
sessions=$root/resources/sessions
out=$root/docs/images
mkdir -p "$out"
# Keep the recent-files list of these runs out of the user's own settings.
config=$(mktemp -d)
trap 'rm -rf "$config"' EXIT

gui() {
    session=$1 picture=$2
    shift 2
    XDG_CONFIG_HOME=$config QT_QPA_PLATFORM=xcb \
        xvfb-run -a -s "-screen 0 1600x1000x24" \
        "$build/bin/sailtank" "$sessions/$session" --screenshot "$out/$picture" "$@"
    echo "wrote $out/$picture"
}

headless() {
    session=$1 picture=$2
    shift 2
    env -u DISPLAY "$build/bin/sailtank-render" "$sessions/$session" --out "$out/$picture" "$@"
}

gui iacc-heel21-leeway2.json gui-iacc-heel21.png --view bow --tab hull
gui iacc-course-change-case1.json gui-iacc-autopilot.png --view plan --tab autopilot
gui wigley-fn0316.json gui-wigley.png --view side --tab procedure
# A run under way: the coupled boat (fast hull model) turning onto its new heading, plots filling in.
gui iacc-course-change-case2.json gui-iacc-course-change-running.png --view plan --tab autopilot \
    --run-for 12
# The CFD towing tank under way in the window (coarse Wigley, Fn 0.316): hull Cp and the waves
# filling in, resistance and Ct in the plot; from below coloured by Cp, from ahead by h.
gui wigley-fn0316-coarse.json gui-wigley-cfd-running.png --hull-forces cfd --view underwater \
    --field cp --tab numerics --run-for 15
gui wigley-fn0316-coarse.json gui-wigley-cfd-waves.png --hull-forces cfd --view bow --field h \
    --tab procedure --run-for 15
headless iacc-heel21-leeway2.json render-iacc-heel21-bow.png --view bow --width 1280 --height 800
headless iacc-heel21-leeway2.json render-iacc-heel21-underwater.png --view underwater \
    --width 1280 --height 800
