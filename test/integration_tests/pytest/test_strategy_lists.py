"""explore.launch starts map_analyzer for exactly the strategies the exploration node calls it for
(strategyUsesLayout in partial_map's strategy factory): a strategy missing from the launch file's list
would run with no analyzer and fall back to the nbv gain on every request."""
import os
import re

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def test_launch_starts_the_analyzer_for_every_layout_strategy():
    factory = open(os.path.join(WS, "src", "partial_map", "src", "strategies", "strategy_factory.cpp")).read()
    body = re.search(r"bool strategyUsesLayout\([^)]*\) \{(.*?)\n\}", factory, re.S).group(1)
    uses_layout = set(re.findall(r'name == "([a-z_]+)"', body))
    launch = open(os.path.join(WS, "launch", "explore.launch")).read()
    listed = re.search(r'name="uses_layout" value="\$\(eval arg\(\'strategy\'\) in \(([^)]*)\)\)"', launch).group(1)
    assert set(re.findall(r"'([a-z_]+)'", listed)) == uses_layout
    assert {"layout", "layout_es", "nbv_es", "layout_gain", "layout_room_first"} <= uses_layout
