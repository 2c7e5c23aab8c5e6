#!/usr/bin/env bash
# scripts/fuzz.sh: runs orient's libFuzzer targets (fuzz/, docs/reliability.md) one after the
# other, each for a given time, and reports executions, executions per second and coverage.
#
#   scripts/fuzz.sh [-t SECONDS] [-b BUILD_DIR] [--merge] [TARGET ...]
#
#   -t SECONDS    time per target (default 60)
#   -b BUILD_DIR  the fuzz build (default build/fuzz; configured and built here when missing:
#                 clang++, RelWithDebInfo, -DORIENT_BUILD_FUZZ=ON)
#   --merge       afterwards, add the new inputs that reach new coverage to the seed corpus
#                 fuzz/corpus/TARGET/ (libFuzzer -merge=1); without it the repository is untouched
#   TARGET        numbers scene euler_sequence convert track (default: all)
#
# New inputs go to BUILD_DIR/fuzz/work/TARGET/, crashes to BUILD_DIR/fuzz/artifacts/TARGET/.
# The exit status is 1 when a target crashed or violated a property (the input is named; turn
# it into a regression test, tests/fuzz_regressions_test.cpp, and add it to the corpus).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=60
build=build/fuzz
merge=0
targets=()
while [ $# -gt 0 ]; do
    case "$1" in
    -t) seconds="$2"; shift 2 ;;
    -b) build="$2"; shift 2 ;;
    --merge) merge=1; shift ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
    esac
done
[ ${#targets[@]} -gt 0 ] || targets=(numbers scene euler_sequence convert track)

if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
        -DORIENT_WERROR=ON -DORIENT_BUILD_FUZZ=ON -DORIENT_BUILD_TESTS=OFF \
        -DORIENT_BUILD_EXAMPLES=OFF -DORIENT_BUILD_CLI=OFF >/dev/null
fi
cmake --build "$build" --target "${targets[@]/%/_fuzz}" -j2

status=0
printf '%-16s %8s %12s %10s %8s %8s %s\n' target seconds executions execs/s cov ft result
for t in "${targets[@]}"; do
    work="$build/fuzz/work/$t"
    artifacts="$build/fuzz/artifacts/$t"
    log="$build/fuzz/$t.log"
    mkdir -p "$work" "$artifacts"
    result=ok
    start=$(date +%s)
    "$build/fuzz/${t}_fuzz" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" \
        "$work" "fuzz/corpus/$t" >"$log" 2>&1 || result=FAILED
    took=$(($(date +%s) - start))
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
    printf '%-16s %8s %12s %10s %8s %8s %s\n' "$t" "$took" "${runs:-?}" "${rate:-?}" "${cov:-?}" \
        "${ft:-?}" "$result"
    if [ "$result" != ok ]; then
        status=1
        grep -E 'property violated|runtime error|ERROR:|what\(\)' "$log" | head -3 | sed 's/^/    /'
        ls "$artifacts" | sed "s|^|    input: $artifacts/|"
    fi
    if [ "$merge" = 1 ]; then
        before=$(ls "fuzz/corpus/$t" | wc -l)
        "$build/fuzz/${t}_fuzz" -merge=1 -max_len=4096 "fuzz/corpus/$t" "$work" >/dev/null 2>&1
        echo "    merged: fuzz/corpus/$t/ has $(ls "fuzz/corpus/$t" | wc -l) inputs (was $before)"
    fi
done
exit $status
