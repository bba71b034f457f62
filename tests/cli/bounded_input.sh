#!/usr/bin/env bash
# Work bounded by the input: streams whose header announces far more frames than they hold,
# endless and binary input, and standard input named twice. Each case runs fapgen under a
# memory limit (ulimit -v, or ASan's RSS limit under the sanitizers) and a time limit, so that
# a regression fails instead of eating the machine.
# Usage: bounded_input.sh FAPGEN EXAMPLES WORK SANITIZE CASE
set -u
fapgen=$1 examples=$2 work=$3 sanitize=$4 case=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2

if [ -n "$sanitize" ]; then
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=1500"
    limit=unlimited
else
    limit=1500000 # KiB of address space
fi

failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# run NAME STATUS ARGS...: runs fapgen, expects the exit status; its output in NAME.out/.err.
run() {
    local name=$1 expected=$2
    shift 2
    (ulimit -v "$limit" && exec timeout 60 "$fapgen" "$@") <"${stdin:-/dev/null}" >"$name.out" \
        2>"$name.err"
    local status=$?
    [ "$status" = "$expected" ] ||
        fail "$name: expected exit $expected, got $status; stderr: $(head -c 600 "$name.err" | tr -d '\0')"
}
# expect NAME FILE REGEX: the file (NAME.out or NAME.err) matches the extended regex.
expect() {
    grep -aEq -- "$3" "$1.$2" ||
        fail "$1: expected $2 to match '$3', found: $(head -c 600 "$1.$2" | tr -d '\0')"
}

mask=$(printf '0 %.0s' $(seq 1 47))1$(printf ' 0%.0s' $(seq 1 20))
pw=$examples/victoria-peak.pw

case $case in
header-count)
    # 10^9 frames announced ("until the stream ends") and the one frame present numbered last.
    printf '2.1 late 25 1000000000\n%s\n999999999 100\n' "$mask" >late.fap
    # 999,999,999 frames announced (a closed count), two present, the second the last.
    printf '2.1 gap 25 999999999\n%s\n0 100\n%s\n999999998 200\n' "$mask" "$mask" >gap.fap
    # 10^9 announced, two present: a live stream that ended.
    printf '2.1 live 25 1000000000\n%s\n0 100\n%s\n1 200\n' "$mask" "$mask" >live.fap

    run info 0 info gap.fap
    expect info out 'frames: +999999999 \(2 present'
    run validate 0 validate gap.fap
    expect validate out 'gap.fap: valid'

    # convert refuses before writing anything: at the header's count, or at the frame.
    run convert-gap 1 convert gap.fap -o gap-out.fap
    expect convert-gap err '^gap.fap:1:12: error: expected at most 10000000 frames to write'
    [ ! -e gap-out.fap ] || fail "convert-gap: wrote gap-out.fap"
    run convert-late 1 convert late.fap -o late-out.fap
    expect convert-late err '^late.fap:3:1: error: expected at most 10000000 frames .* found frame 999999999; --max-frames'
    [ ! -e late-out.fap ] || fail "convert-late: wrote late-out.fap"
    run convert-gap-limit 1 convert gap.fap --max-frames 5 -o gap-out.fap
    expect convert-gap-limit err 'expected at most 5 frames to write'
    run convert-bad-limit 2 convert gap.fap --max-frames 0 -o gap-out.fap
    expect convert-bad-limit err '--max-frames: expected 1 to 1000000000'

    # A live stream that ended: written with the frames it holds, and a header saying so.
    run convert-live 0 convert live.fap -o live-out.fap
    expect convert-live err "warning: the header announces 1000000000 frames .*written with a count of 2, up to the file's last frame"
    [ "$(head -n 1 live-out.fap)" = "2.1 live 25 2" ] ||
        fail "convert-live: header '$(head -n 1 live-out.fap)'"
    run validate-live-out 0 validate --strict live-out.fap
    run convert-live-stdout 0 convert live.fap
    cmp -s convert-live-stdout.out live-out.fap || fail "convert-live-stdout: differs from -o"

    # diff follows the frames present: equal to itself, the counts counted, not visited.
    run diff-gap 0 diff gap.fap gap.fap
    expect diff-gap out '^streams are equal'
    run diff-late 0 diff --format json late.fap late.fap
    expect diff-late out '"frames_compared":1000000000'
    sed 's/^999999998 200$/999999998 250/' gap.fap >gap2.fap
    run diff-gap-differs 1 diff gap.fap gap2.fap
    expect diff-gap-differs out 'FAP 48 head_pitch: max 50, RMS [0-9.e+-]+ AU over 2 frames; 1 beyond tolerance 0, first at frame 999999998'
    # Different rates: each frame of A against B at its time.
    sed '1s/ 25 / 50 /' gap.fap >gap50.fap
    run diff-rates 1 diff gap.fap gap50.fap
    expect diff-rates out 'frame rate: 25 vs 50'

    # analyze keeps what it measures per frame: a frame past its limit is refused where it is.
    run analyze-late 1 analyze late.fap --pw "$pw"
    expect analyze-late err '^late.fap:3:1: error: expected at most 1000000 frames .* to measure, found frame 999999999'
    ;;
endless-input)
    head -c 2097152 /dev/zero | tr '\0' a >long.pw
    printf 'abc\0def 0 0 taai3\n' >nul.pw
    run pw-zero 1 synth --pw /dev/zero -o out.fap
    expect pw-zero err '^/dev/zero:1:1: error: expected text, found a NUL byte'
    run pw-long 1 synth --pw long.pw -o out.fap
    expect pw-long err '^long.pw:1:1048577: error: expected a line of at most 1048576 bytes, found line 1 longer'
    run pw-nul 1 synth --pw nul.pw -o out.fap
    expect pw-nul err '^nul.pw:1:4: error: expected text, found a NUL byte'
    run timing-zero 1 synth --pw "$pw" --timing /dev/zero -o out.fap
    expect timing-zero err '^/dev/zero:1:1: error: expected text, found a NUL byte'
    run timing-zero-audacity 1 synth --pw "$pw" --timing /dev/zero --timing-format audacity -o out.fap
    expect timing-zero-audacity err '^/dev/zero:1:1: error: expected text, found a NUL byte'
    # A format read whole: refused at its first NUL, or past the whole-file limit (endless
    # text from a pipe).
    run timing-zero-textgrid 1 synth --pw "$pw" --timing /dev/zero --timing-format textgrid -o out.fap
    expect timing-zero-textgrid err '^/dev/zero:1:1: error: expected text, found a NUL byte'
    (ulimit -v "$limit" && yes | timeout 60 "$fapgen" synth --pw "$pw" --timing - \
        --timing-format textgrid -o out.fap) >timing-endless.out 2>timing-endless.err
    status=$?
    [ "$status" = 1 ] || fail "timing-endless: expected exit 1, got $status"
    expect timing-endless err '^<stdin>: error: expected a file of at most 268435456 bytes \(256 MiB\)'
    { printf '0\t0.2\ttaai3\n'; cat long.pw; } >long.txt
    run timing-long 1 synth --pw "$pw" --timing long.txt -o out.fap
    expect timing-long err '^long.txt:2:1048577: error: expected a line of at most 1048576 bytes'
    run timing-long-textgrid 1 synth --pw "$pw" --timing long.txt --timing-format textgrid -o out.fap
    expect timing-long-textgrid err '^long.txt:2:1048577: error: expected a line of at most 1048576 bytes'
    run model-zero 1 synth --pw "$pw" --model /dev/zero -o out.fap
    expect model-zero err '^/dev/zero: error: expected a model file of at most 1048576 bytes'
    [ ! -e out.fap ] || fail "a refused input wrote out.fap"
    printf 'a.pw - a.fap\nb.pw\0 - b.fap\n' >manifest.txt
    run batch-nul 2 batch manifest.txt
    expect batch-nul err '^manifest.txt:2:5: error: expected text, found a NUL byte'
    run validate-zero 1 validate /dev/zero
    ;;
stdin-twice)
    run synth 2 synth --pw - --timing - -o out.fap
    expect synth err 'expected at most one input to be .-., found --pw and --timing'
    run synth-model 2 synth --pw - --model - -o out.fap
    expect synth-model err 'found --pw and --model'
    run analyze 2 analyze - --pw - --timing x
    expect analyze err 'found STREAM and --pw'
    printf '%s - out.fap model=-\n' "$pw" >manifest.txt
    run batch 2 batch manifest.txt
    expect batch err '^manifest.txt:1:[0-9]+: error: expected a model settings file, found .-.'
    [ ! -e out.fap ] || fail "batch: wrote out.fap"
    ;;
*)
    echo "unknown case $case"
    exit 2
    ;;
esac
[ "$failures" = 0 ] || exit 1
echo "ok: $case"
