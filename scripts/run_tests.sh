#!/usr/bin/env bash
# Runs every test of the workspace (gtest, pytest, rostest, catkin_lint) after the
# idempotent set-up, and exits non-zero when any test fails, errors or is missing.
# catkin's run_tests target exits 0 on test failures, so the verdict comes from
# catkin_test_results (ROS_ON_DEBIAN P8), with a guard against "0 tests".
set -o pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$WS"
bash setup/install.sh || { echo "tests: set-up failed" >&2; exit 1; }
# shellcheck disable=SC1091
source env.sh

results="$WS/build/test_results"
rm -rf "$results"
echo "[tests] building and running every test (log: build/run_tests.log)"
start=$(date +%s)
if ! catkin_make --source "$WS" -j"$(nproc)" run_tests > build/run_tests.log 2>&1; then
  tail -80 build/run_tests.log >&2
  echo "tests: building or starting the tests failed (see build/run_tests.log)" >&2
  exit 1
fi
echo "[tests] ran in $(( $(date +%s) - start )) s"

summary=$(catkin_test_results --all "$results" 2>&1); rc=$?
echo "$summary"
[ $rc -eq 0 ] || catkin_test_results --verbose "$results" 2>&1 | grep -vE '^(Summary|.*: [0-9]+ tests, 0 errors, 0 failures)' | tail -120 >&2

line=$(echo "$summary" | grep -E '^Summary: ' | tail -1)
total=$(echo "$line" | sed -nE 's/^Summary: ([0-9]+) tests.*/\1/p')
errors=$(echo "$line" | sed -nE 's/.* ([0-9]+) errors.*/\1/p')
failures=$(echo "$line" | sed -nE 's/.* ([0-9]+) failures.*/\1/p')
skipped=$(echo "$line" | sed -nE 's/.* ([0-9]+) skipped.*/\1/p')
total=${total:-0}; errors=${errors:-0}; failures=${failures:-0}; skipped=${skipped:-0}
failed=$((errors + failures))
passed=$((total - failed - skipped))
echo "tests: ${passed} passed, ${failed} failed, ${skipped} skipped"
if [ "$total" -eq 0 ]; then
  echo "tests: no test ran" >&2
  exit 1
fi
[ $rc -eq 0 ] && [ $failed -eq 0 ]
