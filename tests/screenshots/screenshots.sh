#!/bin/sh
# Screenshots of every panel under Xvfb. Builds nothing.
# Usage: tests/screenshots/screenshots.sh BUILD_DIR [OUT_DIR]   (needs the target ardrone-screenshots)
set -eu
build=${1:?usage: screenshots.sh BUILD_DIR [OUT_DIR]}
out=${2:-$build/screenshots}
tool="$build/bin/ardrone-screenshots"
[ -x "$tool" ] || { echo "screenshots.sh: $tool missing (cmake --build $build --target ardrone-screenshots)" >&2; exit 2; }
display=:99
Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT INT TERM
sleep 1
DISPLAY=$display "$tool" "$out" 1580x980
