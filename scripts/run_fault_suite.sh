#!/usr/bin/env bash
# The fault suite alone (test/integration_tests/fault_suite/): nodes of real short episodes on the
# small world SIGKILLed at seeded random simulated times, and the runner killed mid-sweep; each test
# states the expected outcome (the package READMEs' "Failure behaviour" tables). About 3-4 minutes on
# 2 cores. Extra arguments go to pytest (e.g. -k planner); FAULT_SUITE_SEED=N draws other kill times.
# scripts/run_tests.sh runs it too (target run_tests_integration_tests_pytest_fault_suite).
set -o pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$WS"
bash setup/install.sh > /dev/null || { echo "fault suite: set-up failed (run bash setup/install.sh)" >&2; exit 1; }
# shellcheck disable=SC1091
source env.sh
start=$(date +%s)
python3 -m pytest -q -s test/integration_tests/fault_suite "$@"
rc=$?
echo "fault suite: exit $rc in $(( $(date +%s) - start )) s"
exit $rc
