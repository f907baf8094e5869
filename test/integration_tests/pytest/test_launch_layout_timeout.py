"""explore.launch's layout call timeout: 60 wall s in lockstep (a timeout that fires under load would
change a reproducible run), 10 s free-running, and an explicit value wins (doc/interfaces.md). Read from
what roslaunch would set (--dump-params), so the launch file's own evaluation of its arguments is checked."""
import os
import subprocess

import pytest
import yaml

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
LAUNCH = os.path.join(WS, "launch", "explore.launch")


def layout_timeout(*args):
    out = subprocess.run(["roslaunch", "--dump-params", LAUNCH, "world:=small"] + list(args),
                         check=True, capture_output=True, text=True, timeout=120).stdout
    return yaml.safe_load(out)["/exploration/layout_timeout"]


@pytest.mark.parametrize("args, expected", [
    ((), 60),                                   # sync:=true is the default: lockstep
    (("sync:=false",), 10),
    (("sync:=False",), 10),
    (("sync:=true", "layout_timeout:=7.5"), 7.5),
])
def test_layout_timeout_follows_lockstep(args, expected):
    assert float(layout_timeout(*args)) == expected
