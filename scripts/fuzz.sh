#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang-14, in build-fuzz) and runs
# each for SECONDS, one after the other at the lowest priority, then prints
# per target: executions, coverage (cov/ft of libFuzzer's final stats) and
# crashes of this run (inputs left in the folder by earlier runs are not
# counted). A crash is saved under build-fuzz/crashes/<target>/ and the
# target restarts on its grown corpus for the rest of its time.
#
#   scripts/fuzz.sh SECONDS [TARGET...]     (default: every target)
#
# The build goes through the machine's shared build lock; set
# LADDERFLOW_FUZZ_NO_BUILD=1 to run what is already built.
set -euo pipefail

seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build=${LADDERFLOW_FUZZ_BUILD:-$source_dir/build-fuzz}
all_targets=(fuzz_graph fuzz_scene fuzz_pcd fuzz_ply fuzz_stl fuzz_obj)
if [ $# -gt 0 ]; then targets=("$@"); else targets=("${all_targets[@]}"); fi

if [ "${LADDERFLOW_FUZZ_NO_BUILD:-0}" != 1 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$source_dir" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
      -DLADDERFLOW_FUZZ=ON -DLADDERFLOW_BUILD_TESTS=OFF -DLADDERFLOW_BUILD_BENCHMARKS=OFF >/dev/null
  fi
  flock /tmp/ladderflow-build.lock nice -n 10 cmake --build "$build" -j2 --target "${targets[@]}"
fi

python3 "$source_dir/fuzz/make_seeds.py" "$source_dir" "$build/seeds"
# Leaks are not what these runs look for, and PCL's and VTK's static
# caches would be reported as such at every exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}

summary=()
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target
  crashes=$build/crashes/$target
  logs=$build/logs/$target
  mkdir -p "$corpus" "$crashes" "$logs"
  executions=0 runs=0 cov=? ft=?
  # What this run finds is what is newer than this mark.
  stamp=$logs/started
  : >"$stamp"
  started=$(date +%s)
  while :; do
    left=$((seconds - ($(date +%s) - started)))
    [ "$left" -gt 0 ] || break
    runs=$((runs + 1))
    log=$logs/run$runs.log
    # Exit status is the fuzzer's verdict; the log holds the numbers.
    nice -n 19 "$build/fuzz/$target" "$corpus" "$build/seeds/$target" \
      -max_total_time="$left" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$crashes/" >"$log" 2>&1 &
    fuzzer=$!
    wait "$fuzzer" || true
    # The input file the run wrote in /dev/shm (named by its process id).
    rm -f /dev/shm/ladderflow-fuzz-"$fuzzer".*
    executions=$((executions + $(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 | grep . || echo 0)))
    last=$(grep -E '^#[0-9]+.*cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
    if [ -n "$last" ]; then
      cov=$(sed -E 's/.*cov: ([0-9]+).*/\1/' <<<"$last")
      ft=$(sed -E 's/.*ft: ([0-9]+).*/\1/' <<<"$last")
    fi
    # A run that ends early without an artifact (an error of the fuzzer
    # itself) would loop for ever: stop there.
    grep -qE '^artifact_prefix|Test unit written to' "$log" || break
  done
  found=$(find "$crashes" -type f -newer "$stamp" \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | wc -l)
  line=$(printf '%-11s %6ss  executions %10s  cov %5s  ft %6s  crashes %s' "$target" "$(($(date +%s) - started))" "$executions" "$cov" "$ft" "$found")
  echo "$line"
  summary+=("$line")
done
echo "---"
printf '%s\n' "${summary[@]}"
