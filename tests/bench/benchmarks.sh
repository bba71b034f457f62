#!/usr/bin/env bash
# Every whole-program figure of docs/performance.md, each beside its baseline measured in the
# same run, then the kernels (Google Benchmark). Prints figures; never judges them.
#
#   tests/bench/benchmarks.sh [BUILD_DIR]      (default: build)
#
#   1. synth of 1 h and 10 h of input (head + lips): frames/s against `cat` of the output to
#      /dev/null, peak memory of each and of 10 h against 1 h, and the time to the first frame
#      out of `synth --live --timing -` fed one PW at a time (tests/bench/synth_speed.sh);
#   2. validate, info, diff, convert and analyze of the 10 h stream: MB/s against `wc -l` of
#      the same file, and peak memory;
#   3. build/tests/bench/fapgen_bench, when Google Benchmark was found.
# Needs /usr/bin/time (Debian package `time`) and python3.
set -euo pipefail

build=${1:-build}
fapgen=$build/cli/fapgen
here=$(cd "$(dirname "$0")" && pwd)
if [[ ! -x $fapgen ]]; then
    echo "$0: $fapgen is not an executable (build first: cmake --build $build)" >&2
    exit 2
fi
for tool in /usr/bin/time python3; do
    if ! command -v "$tool" >/dev/null; then
        echo "$0: $tool is missing (Debian packages time, python3)" >&2
        exit 2
    fi
done
export BENCH_WORK
BENCH_WORK=$(mktemp -d)
trap 'rm -rf "$BENCH_WORK"' EXIT

echo "== 1. synth (head + lips), baseline: cat of the output to /dev/null; memory; first frame"
bash "$here/synth_speed.sh" "$fapgen" 1 10

stream=$BENCH_WORK/h10.fap
size=$(stat -c %s "$stream")
echo
echo "== 2. reading the 10 h stream ($((size / 1000000)) MB), baseline: wc -l of the same file"
printf '%-36s %8s %8s %10s %9s\n' command "wall s" "cpu s" "MB/s" "peak MB"
# Runs a command three times under /usr/bin/time -v and prints the fastest run.
measure() {
    local label=$1 bytes=$2
    shift 2
    local best=""
    for run in 1 2 3; do
        /usr/bin/time -v -o "$BENCH_WORK/time.txt" "$@" >/dev/null 2>"$BENCH_WORK/err.txt" || {
            echo "$label: failed:" >&2
            cat "$BENCH_WORK/err.txt" >&2
            return 1
        }
        local line
        line=$(awk -F': ' '
            /Elapsed \(wall clock\)/ { n = split($2, p, ":"); w = 0; for (i = 1; i <= n; i++) w = w * 60 + p[i] }
            /User time|System time/ { c += $2 }
            /Maximum resident set size/ { m = $2 / 1024 }
            END { printf "%.3f %.2f %.1f", w, c, m }' "$BENCH_WORK/time.txt")
        if [[ -z $best ]] || awk -v a="$line" -v b="$best" 'BEGIN { split(a, x, " "); split(b, y, " "); exit !(x[1] < y[1]) }'; then
            best=$line
        fi
    done
    awk -v l="$label" -v r="$best" -v b="$bytes" 'BEGIN {
        split(r, x, " "); w = x[1] > 0 ? x[1] : 0.001
        printf "%-36s %8.3f %8.2f %10.0f %9.1f\n", l, x[1], x[2], b / 1e6 / w, x[3] }'
}
measure "wc -l (baseline)" "$size" wc -l "$stream"
measure "fapgen validate" "$size" "$fapgen" validate -q "$stream"
measure "fapgen info" "$size" "$fapgen" info "$stream"
measure "fapgen diff A A (MB of both)" "$((2 * size))" "$fapgen" diff "$stream" "$stream"
measure "fapgen convert -o /dev/null" "$size" "$fapgen" convert "$stream" -o /dev/null
measure "fapgen analyze" "$size" "$fapgen" analyze "$stream" --pw "$BENCH_WORK/h10.pw" \
    --timing "$BENCH_WORK/h10.txt" --timing-format audacity

echo
echo "== 3. kernels (Google Benchmark)"
if [[ -x $build/tests/bench/fapgen_bench ]]; then
    "$build/tests/bench/fapgen_bench" --benchmark_min_time=0.5
else
    echo "($build/tests/bench/fapgen_bench was not built: Debian package libbenchmark-dev)"
fi
