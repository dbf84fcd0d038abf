#!/bin/sh
# Runs a GUI test on a virtual X server (Mesa llvmpipe GLX), so it needs no display of its own.
# xvfb-run -a picks a free server number; 24-bit depth for the OpenGL view.
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
