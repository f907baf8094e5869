"""catkin_lint must run clean (no warnings at -W2) on every package of the workspace."""
import os
import subprocess

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def test_catkin_lint_clean():
    # --ignore missing_directory: we lint the source space before install dirs exist is fine;
    # everything else (deps, install rules, CMake order) must be clean.
    proc = subprocess.run(["catkin_lint", "-W2", "--strict", "--quiet", WS],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
