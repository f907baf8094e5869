"""decision_table: one row per goal request from decisions.jsonl, the pickups, the choices `nearest` and
the nbv-like rule would have made, the revealed share against the predicted gain, and bad logs."""
import csv
import json
import os

import pytest

from exploration_experiments.reports import decision_table


def frontier(fid, path, visible, gain, utility, evaluated=True, dropped="", reachable=True):
    return {"id": fid, "path_m": path, "visible_m2": visible, "gain": gain, "utility": utility,
            "evaluated": evaluated, "dropped": dropped, "reachable": reachable}


def request(t, pct, chosen, frontiers, robot=(0.0, 0.0), goal=(1.0, 0.0)):
    return {"type": "goal_request", "sim_time_s": t, "explored_pct": pct, "status": "GOAL", "action": "sent",
            "chosen_frontier_id": chosen, "frontiers": frontiers, "robot": list(robot), "goal": list(goal)}


# Three frontiers: 1 is near with little to see, 2 far with a room behind it, 3 dropped by a rule.
# The layout-like run scores only 2 (F'), and its goal went to 1: an on-the-way pickup.
REQUESTS = [
    request(0.0, 10.0, 1, [frontier(1, 2.0, 4.0, 0.0, 0.0, evaluated=False),
                           frontier(2, 10.0, 40.0, 60.0, 0.5),
                           frontier(3, 1.0, 0.1, 0.0, 0.0, evaluated=False, dropped="little_unknown")]),
    request(8.0, 12.5, 2, [frontier(2, 8.0, 40.0, 60.0, 0.5)], robot=(1.0, 0.0), goal=(9.0, 0.0)),
    request(30.0, 20.0, -1, []),
]


def test_rows_count_offered_scored_and_f_prime_and_mark_the_pickup():
    rows = decision_table.decision_rows(REQUESTS, alpha=0.5, gain_floor=10.0, free_area_m2=200.0)
    first = rows[0]
    assert (first["offered"], first["dropped"], first["scored"], first["with_gain"]) == (2, 1, 1, 1)
    assert first["chosen_id"] == 1 and first["strategy_argmax_id"] == 2 and first["pickup"] == 1
    assert first["nearest_id"] == 1 and first["agrees_nearest"] == 1
    assert first["nearest_path_m"] == 2.0 and first["nearest_scored"] == 0  # outside F'
    # nbv-like: frontier 1 has distance term 0.8 and gain term 0.1, frontier 2 has 0 and 1.0.
    assert first["nbv_like_id"] == 2 and first["agrees_nbv_like"] == 0
    assert first["revealed_pct"] == pytest.approx(2.5)
    assert first["revealed_m2"] == pytest.approx(5.0)
    assert first["revealed_over_gain"] == ""  # the pickup's own gain was 0: no ratio
    second = rows[1]
    assert second["pickup"] == 0 and second["revealed_m2"] == pytest.approx(15.0)
    assert second["revealed_over_gain"] == pytest.approx(15.0 / 60.0)
    assert rows[2]["chosen_id"] == "" and rows[2]["revealed_pct"] == ""


def test_a_goal_turning_the_robot_back_is_a_reversal():
    out, back, side = (1.0, 0.0), (-5.0, 0.1), (1.0, 6.0)
    reqs = [request(0, 1, 1, [frontier(1, 1, 1, 1, 1)], (0, 0), out),
            request(1, 2, 1, [frontier(1, 1, 1, 1, 1)], (1, 0), back),      # 180 degrees: reversal
            request(2, 3, -1, []),                                          # no goal: compared across
            request(3, 4, 1, [frontier(1, 1, 1, 1, 1)], (-5, 0), side)]     # 135 degrees from back
    rows = decision_table.decision_rows(reqs)
    assert [r["reversal"] for r in rows] == ["", 1, "", 1]
    reqs[3]["goal"] = [-11.0, 3.0]  # about 27 degrees from back: no reversal
    assert decision_table.decision_rows(reqs)[3]["reversal"] == 0


def test_alpha_one_is_the_nearest_frontier():
    rows = decision_table.decision_rows(REQUESTS[:1], alpha=1.0, gain_floor=0.0)
    assert rows[0]["nbv_like_id"] == 1
    assert rows[0]["revealed_m2"] == ""  # no free area given


def test_totals_are_over_the_requests_that_sent_a_goal():
    t = decision_table.totals(decision_table.decision_rows(REQUESTS, 0.5, 10.0, 200.0))
    assert t["requests"] == 3 and t["goals"] == 2 and t["pickups"] == 1
    assert t["agrees_nearest"] == pytest.approx(1.0)
    assert t["nearest_not_scored"] == pytest.approx(0.5) and t["median_extra_path_m"] == pytest.approx(0.0)
    assert t["median_revealed_over_gain"] == pytest.approx(0.25)


def write_log(directory, lines):
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "decisions.jsonl"), "w") as f:
        f.write("\n".join(lines) + "\n")


def test_command_writes_decisions_csv_beside_the_log(tmp_path, capsys):
    episode = str(tmp_path / "ep")
    write_log(episode, [json.dumps(r) for r in REQUESTS] + [json.dumps({"type": "frontier_check"})])
    assert decision_table.main([episode, "--alpha", "0.5"]) == 0
    with open(os.path.join(episode, "decisions.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 and list(rows[0]) == decision_table.COLUMNS
    assert "pickups 1" in capsys.readouterr().out


def test_a_broken_line_is_a_clear_error_for_the_command_and_nothing_for_the_runner(tmp_path):
    episode = str(tmp_path / "ep")
    write_log(episode, [json.dumps(REQUESTS[0]), "{not json"])
    with pytest.raises(SystemExit, match="line 2 is not JSON"):
        decision_table.main([episode])
    assert decision_table.write_decision_table(episode) is None
    assert not os.path.exists(os.path.join(episode, "decisions.csv"))


def test_missing_log_and_bad_alpha(tmp_path):
    with pytest.raises(SystemExit, match="has no decisions.jsonl"):
        decision_table.main([str(tmp_path)])
    assert decision_table.write_decision_table(str(tmp_path)) is None
    write_log(str(tmp_path / "ep"), [json.dumps(REQUESTS[0])])
    with pytest.raises(SystemExit, match="must be in"):
        decision_table.main([str(tmp_path / "ep"), "--alpha", "1.5"])


def test_an_unreadable_world_is_an_error_for_the_command_only(tmp_path):
    episode = str(tmp_path / "ep")
    write_log(episode, [json.dumps(r) for r in REQUESTS])
    with pytest.raises(SystemExit, match="cannot read the world"):
        decision_table.main([episode, "--world", str(tmp_path / "missing.world")])
    totals = decision_table.write_decision_table(episode, str(tmp_path / "missing.world"))
    assert totals["goals"] == 2


