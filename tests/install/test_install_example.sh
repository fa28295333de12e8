#!/usr/bin/env bash
# Installs ladderflow into a temporary prefix, builds the out-of-tree
# example plugin against it with one CMake call, and runs a graph that uses
# it through LADDERFLOW_PLUGIN_PATH. Usage: test_install_example.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/examples/centroid_registration" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
test -f "$work/example/plugins/libladderflow_registration_centroid.so"
# Without the path the type is unknown (exit 2, naming the node)...
set +e
"$work/prefix/bin/ladderflow" validate "$source/examples/centroid_registration/graph.yaml" > "$work/without.log" 2>&1
status=$?
set -e
[[ $status -eq 2 ]] || { echo "expected exit 2 without the plugin path, got $status"; cat "$work/without.log"; exit 1; }
grep -q "node 'align': unknown node type 'registration.centroid'" "$work/without.log"
# ...with it, the graph runs and the pose is the centroid offset (1, 2, 3).
LADDERFLOW_PLUGIN_PATH="$work/example/plugins" "$work/prefix/bin/ladderflow" run \
  "$source/examples/centroid_registration/graph.yaml" --quiet --output "$work/result.json"
python3 - "$work/result.json" <<'PY'
import json, sys
pose = json.load(open(sys.argv[1]))["T_sensor_model"]
t = [pose[0][3], pose[1][3], pose[2][3]]
assert all(abs(a - b) < 0.1 for a, b in zip(t, [1, 2, 3])), t
print("translation", t)
PY
echo "installed example plugin ran"
