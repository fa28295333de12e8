#!/usr/bin/env bash
# The README's first command: set up, build, and run the default ladder
# graph on the bundled scan. The result goes to build/result.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/bin/ladderflow run graphs/ladder.yaml --output build/result.json "$@"
echo "result: build/result.json"
