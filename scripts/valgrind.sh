#!/usr/bin/env bash
# scripts/valgrind.sh [BUILD_DIR]: Valgrind's memcheck over the orient tool, as the CLI tests run
# it. Builds a Debug tool and the CLI test programs without sanitizers (default BUILD_DIR:
# build/valgrind), then runs each test program with every `orient` it starts wrapped in
#   valgrind --tool=memcheck --error-exitcode=99 --leak-check=full
# (through ORIENT_CLI_WRAPPER, which tests/cli/run_orient.hpp honours). A memcheck error or a
# leak makes that run exit with 99, which fails its test; Valgrind's reports go to
# BUILD_DIR/valgrind-logs/vg.PID.log (empty when clean) and are summarised at the end.
#
# Environment: CXX (compiler, default g++), JOBS (build jobs, default 2), FILTER (a GoogleTest
# filter, default: everything but the tests that measure memory or stream millions of lines,
# whose point is lost under Valgrind and which take minutes there, and the 900 REP pairs, whose
# conversions the other tests run too: 900 starts of orient take half an hour under memcheck).
#
# Exit status: 0 when every test passed and Valgrind reported nothing, 1 otherwise.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/valgrind}
command -v valgrind > /dev/null || { echo "valgrind.sh: valgrind is not installed" >&2; exit 1; }

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="${CXX:-g++}" \
    -DORIENT_WERROR=ON -DORIENT_SANITIZE= > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log" >&2; exit 1; }
programs=(cli_test interpolate_cli_test animate_cli_test presets_cli_test abuse_cli_test)
cmake --build "$build" --target orient_cli "${programs[@]}" -j "${JOBS:-2}"

logs=$build/valgrind-logs
rm -rf "$logs"
mkdir -p "$logs"
export ORIENT_CLI_WRAPPER="valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
--quiet --log-file=$logs/vg.%p.log"
slow='*MillionLines*:*Million*:*HundredMegabyte*:*BoundedMemory*:*EveryPairOfAllThirtyReps*'
filter=${FILTER:-*:-$slow}

failed=()
for p in "${programs[@]}"; do
    echo "== $p (orient under memcheck; filter $filter)"
    start=$(date +%s)
    if ! "$build/tests/cli/$p" --gtest_filter="$filter" --gtest_brief=1; then
        failed+=("$p")
    fi
    echo "   $(($(date +%s) - start)) s"
done

runs=$(find "$logs" -name 'vg.*.log' | wc -l)
reports=$(find "$logs" -name 'vg.*.log' -size +0 | wc -l)
echo "== memcheck: $runs runs of orient, $reports with a report"
if [ "$reports" -gt 0 ]; then
    find "$logs" -name 'vg.*.log' -size +0 | head -5 | while read -r f; do
        echo "--- $f"
        head -40 "$f"
    done
fi
if [ "${#failed[@]}" -gt 0 ] || [ "$reports" -gt 0 ]; then
    echo "valgrind.sh: FAILED (test programs failed: ${failed[*]:-none}; reports: $reports)" >&2
    exit 1
fi
echo "valgrind.sh: clean"
