#!/usr/bin/env bash
# Synthesis speed of `fapgen synth` (head + lips, the defaults) on long inputs, against the
# floor of reading the output back with `cat`. Prints figures; never asserts a time.
#
#   tests/bench/synth_speed.sh build/cli/fapgen [HOURS...]     (default: 1 10)
#
# The inputs are the bundled example (examples/victoria-peak.pw and .txt) repeated until the
# utterance lasts HOURS hours, each copy's timing shifted by the example's length. Every
# `fapgen synth` run is timed three times, each followed by `cat OUT > /dev/null`, and peak
# memory comes from /usr/bin/time -v (Debian package `time`). Then the peak memory of the
# longest input against the shortest (synth reads and writes PW by PW, so it should not grow),
# and, with python3, how soon `fapgen synth --live --timing -` fed one PW at a time through a
# pipe gives its first frames (tests/synth/streaming_cli_test.py live).
set -euo pipefail

if [[ $# -lt 1 ]]; then
    echo "usage: $0 FAPGEN [HOURS...]" >&2
    exit 2
fi
fapgen=$1
shift
hours=("$@")
[[ ${#hours[@]} -eq 0 ]] && hours=(1 10)
runs=${SYNTH_SPEED_RUNS:-3}

if [[ ! -x $fapgen ]]; then
    echo "$0: $fapgen is not an executable" >&2
    exit 2
fi
if [[ ! -x /usr/bin/time ]]; then
    echo "$0: /usr/bin/time is missing (Debian package 'time'): peak memory cannot be measured" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
examples=$here/../../examples
# With BENCH_WORK set (tests/bench/benchmarks.sh), the inputs and outputs are kept there.
if [[ -n ${BENCH_WORK:-} ]]; then
    work=$BENCH_WORK
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi

# Writes $work/hN.pw and $work/hN.txt: the example repeated for N hours.
generate() {
    local h=$1
    local length
    length=$(awk 'END { print $2 }' "$examples/victoria-peak.txt")
    local copies
    copies=$(awk -v h="$h" -v l="$length" 'BEGIN { n = h * 3600 / l; c = int(n); if (c < n) c++; print c }')
    awk -v n="$copies" '!/^#/ && NF { line[++count] = $0 }
        END { for (i = 0; i < n; i++) for (j = 1; j <= count; j++) print line[j] }' \
        "$examples/victoria-peak.pw" >"$work/h$h.pw"
    awk -v n="$copies" -v l="$length" -F '\t' '{ s[NR] = $1; e[NR] = $2; p[NR] = $3 }
        END {
            for (i = 0; i < n; i++)
                for (j = 1; j <= NR; j++)
                    printf "%.6f\t%.6f\t%s\n", s[j] + i * l, e[j] + i * l, p[j]
        }' "$examples/victoria-peak.txt" >"$work/h$h.txt"
}

# Seconds since the epoch, with nanoseconds.
now() { date +%s.%N; }

declare -A peaks
# "cpu s" is user + system time: on a shared machine it moves less than the wall time.
printf '%-5s %-4s %10s %8s %10s %14s %10s %10s\n' hours run "synth s" "cpu s" frames "frames/s" "cat s" "peak MB"
for h in "${hours[@]}"; do
    generate "$h"
    out=$work/h$h.fap
    for ((run = 1; run <= runs; run++)); do
        start=$(now)
        /usr/bin/time -v -o "$work/time.txt" "$fapgen" synth --pw "$work/h$h.pw" \
            --timing "$work/h$h.txt" --timing-format audacity -o "$out" --name bench.fap
        end=$(now)
        cat_start=$(now)
        cat "$out" >/dev/null
        cat_end=$(now)
        frames=$(head -n 1 "$out" | awk '{ print $4 }')
        peak_kb=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$work/time.txt")
        peaks[$h]=$peak_kb
        cpu=$(awk -F: '/User time|System time/ { sum += $2 } END { print sum }' "$work/time.txt")
        awk -v h="$h" -v r="$run" -v s="$start" -v e="$end" -v c="$cpu" -v f="$frames" \
            -v cs="$cat_start" -v ce="$cat_end" -v kb="$peak_kb" 'BEGIN {
                t = e - s
                printf "%-5s %-4s %10.3f %8.2f %10d %14.0f %10.3f %10.1f\n", h, r, t, c, f, f / t, ce - cs, kb / 1024
            }'
    done
done

# Peak memory of the longest input against the shortest (the last run of each).
if [[ ${#hours[@]} -gt 1 ]]; then
    first=${hours[0]}
    last=${hours[${#hours[@]}-1]}
    awk -v a="$first" -v b="$last" -v ka="${peaks[$first]}" -v kb="${peaks[$last]}" 'BEGIN {
        printf "peak memory: %.1f MB for %s h, %.1f MB for %s h (%+.1f %%)\n", ka / 1024, a, kb / 1024, b, (kb - ka) * 100 / ka
    }'
fi

# Time to the first frame out of a pipe fed one PW at a time.
if command -v python3 >/dev/null; then
    python3 "$here/../synth/streaming_cli_test.py" live "$fapgen" "$examples/victoria-peak.pw" \
        "$examples/victoria-peak.txt"
fi
