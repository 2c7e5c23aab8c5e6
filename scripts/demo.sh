#!/usr/bin/env bash
# The main job: builds orient (the library's examples and the `orient` tool), runs the lecture
# tour (the lecture "Representing Orientations" walked through with orient, each claim checked
# numerically), then animates two demo scenes from examples/scenes/ with `orient animate`,
# writing for each an interactive 3D page (--html: opens from disk, no network), the SVG plots
# (--svg) and the samples (--out CSV) into out/demo/, and says where they are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-packages.sh cmake ninja-build g++ libcli11-dev nlohmann-json3-dev
# The --html viewer bundles three.js from the npm registry at build time: it needs Node.js and
# npm (this machine kind has Node.js 20 with npm; Debian's own packages otherwise).
command -v node >/dev/null || bash scripts/ensure-packages.sh nodejs
command -v npm >/dev/null || bash scripts/ensure-packages.sh npm
cmake -S . -B build/demo -G Ninja -DCMAKE_BUILD_TYPE=Release -DORIENT_BUILD_TESTS=OFF \
    -DORIENT_BUILD_EXAMPLES=ON -DORIENT_BUILD_CLI=ON >/dev/null
cmake --build build/demo --target lecture_tour orient_cli
./build/demo/examples/lecture_tour

orient=./build/demo/src/cli/orient
out=out/demo
mkdir -p "$out"
echo
echo "=== orient animate: two demo scenes (examples/scenes/, schema in docs/scene.md)"
for scene in drone_keys coaster_loop; do
    "$orient" animate "examples/scenes/$scene.json" --html "$out/$scene.html" \
        --svg "$out/$scene.svg" --out "$out/$scene.csv"
    samples=$(($(wc -l <"$out/$scene.csv") - 1))
    echo "$scene: $samples samples (time, position, quaternion x y z w, Euler angles)"
done
echo
echo "Written (open the .html files in a browser: orbit with the mouse, play, compare LERP,"
echo "SLERP and SQUAD, and Euler-angle against quaternion interpolation):"
for f in "$out"/*; do
    echo "  $(realpath "$f")"
done
