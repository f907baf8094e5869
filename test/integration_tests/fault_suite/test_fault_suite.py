"""Fault suite: each node of a real episode (the small world, lockstep, as fast as it goes; the planner
also once free-running, sync:=false) is SIGKILLed
at a seeded random simulated time, and the outcome the package READMEs state ("Failure behaviour")
is checked on what the episode's results say. The runner killed mid-sweep: test_runner_killed.py.
Run alone: scripts/run_fault_suite.sh."""
import time

import pytest

from fault_episode import FaultEpisode, kill_time

CRASH_WITHIN_S = 30.0   # wall seconds from the kill to a crashed summary.json
# The runner's grace after a node died (20 s by default), short here so that an episode the runner
# wrongly ends as crashed after a death the stack survives shows within these short episodes.
SHORT_GRACE_S = 3.0
CLOCK_SKEW_S = 5.0   # free-running: how far one node's /clock may lag another's under load [simulated s]


def goal_times(goals, column):
    return [float(g[column]) for g in goals if g.get(column)]


def check_rows_up_to(episode, killed, summary, goal_out_recorded=True):
    """summary.json, timeseries.csv and goals.csv are there, the rows reach the kill and the summary is
    their last row (doc/interfaces.md, summary.json of a crashed run)."""
    rows = episode.timeseries()
    assert rows, "timeseries.csv must keep the rows written before the kill"
    # The navigator's clock starts at the first step with a map (0.1 s) and samples every simulated second.
    assert rows[-1]["sim_time_s"] >= killed["sim_time_s"] - 2.5, (
        "timeseries.csv must reach the kill at %.1f s; it ends at %.1f s" % (killed["sim_time_s"],
                                                                              rows[-1]["sim_time_s"]))
    assert summary["sim_time_s"] == pytest.approx(rows[-1]["sim_time_s"], abs=1e-3), (
        "the crashed summary is the last row written")
    assert summary["explored_pct"] == pytest.approx(rows[-1]["explored_pct"], abs=1e-3)
    goals = episode.goals()
    assert goals is not None, "goals.csv must be written up to the kill"
    if goal_out_recorded:
        # The navigator ended the run itself: the goal out at the kill is in goals.csv as preempted.
        assert len(goals) >= 1, "at least the goal out at the kill is in goals.csv"
    assert all(float(g["sim_time_s"]) <= rows[-1]["sim_time_s"] + 1.0 for g in goals)


def test_map_analyzer_killed_falls_back_and_continues(tmp_path):
    """map_analyzer SIGKILLed: the layout strategy falls back to nbv for every later goal, and the run
    goes on to its end (not crashed)."""
    at = kill_time("map_analyzer", 10.0, 25.0)
    episode = FaultEpisode(tmp_path, strategy="layout", time_limit=at + 150.0, died_grace_s=SHORT_GRACE_S).start()
    killed = episode.kill("map_analyzer", at)
    summary = episode.finish()
    print("fault suite: the run went on %.1f wall s after the kill" % (episode.finished_wall - killed["wall_time"]))
    assert summary["termination"] != "crashed", (
        "map_analyzer killed: expected fallback and continue, got crashed (%s)" % summary.get("crash_reason"))
    assert summary["fallbacks"] >= 1, "map_analyzer killed: every later layout call must fall back (fallbacks > 0)"
    chosen = goal_times(episode.goals(), "chosen_sim_time_s")
    assert any(t > killed["sim_time_s"] for t in chosen), (
        "map_analyzer killed at %.1f s: goals must still be chosen after it (chosen at %s)" % (killed["sim_time_s"],
                                                                                               chosen))


def test_exploration_killed_navigator_waits_counts_and_goes_on(tmp_path):
    """The exploration node SIGKILLed: explore.launch respawns it, the navigator's request waits for
    the service to come back, counts the failed call (summary.json next_goal_failures) and the run
    goes on with new goals (not crashed)."""
    at = kill_time("exploration", 10.0, 25.0)
    episode = FaultEpisode(tmp_path, time_limit=at + 30.0, died_grace_s=SHORT_GRACE_S).start()
    killed = episode.kill("exploration", at)
    summary = episode.finish()
    assert summary["termination"] != "crashed", (
        "exploration killed: expected wait and go on after the respawn, got crashed (%s)"
        % summary.get("crash_reason"))
    assert summary["next_goal_failures"] >= 1, (
        "exploration killed: the failed next_goal call must be counted (next_goal_failures >= 1)")
    chosen = goal_times(episode.goals(), "chosen_sim_time_s")
    assert any(t > killed["sim_time_s"] for t in chosen), (
        "exploration killed at %.1f s: the respawned node must give goals again (chosen at %s)"
        % (killed["sim_time_s"], chosen))


def test_planner_killed_fails_current_goal_and_goes_on(tmp_path):
    """The planner (move_base stand-in) SIGKILLed while a goal is out: explore.launch respawns it,
    that goal ends failed with a reason in goals.csv, and later goals are driven to (not crashed)."""
    at = kill_time("planner", 10.0, 25.0)
    episode = FaultEpisode(tmp_path, time_limit=at + 60.0, died_grace_s=SHORT_GRACE_S).start()
    killed = episode.kill("move_base", at, state="exploring")
    summary = episode.finish()
    assert summary["termination"] != "crashed", (
        "planner killed: expected the navigator to go on after the respawn, got crashed (%s)"
        % summary.get("crash_reason"))
    goals = episode.goals()
    failed_after = [g for g in goals if g["outcome"] == "failed" and float(g["sim_time_s"]) >= killed["sim_time_s"] - 1.0]
    assert failed_after, "planner killed at %.1f s with a goal out: that goal must end failed (goals.csv: %s)" % (
        killed["sim_time_s"], [(g["sim_time_s"], g["outcome"]) for g in goals])
    assert failed_after[0]["reason"], "the failed goal must say why (goals.csv reason)"
    lost_at = float(failed_after[0]["sim_time_s"])
    # Once the planner is back the goal is known to be lost: it fails then, not after the robot stood
    # still for the 30 s progress timeout.
    assert lost_at - killed["sim_time_s"] < 10.0, (
        "planner killed at %.1f s: the goal it had must fail as soon as it is back, failed at %.1f s (%s)"
        % (killed["sim_time_s"], lost_at, failed_after[0]["reason"]))
    later = [g for g in goals if float(g["sim_time_s"]) > lost_at]
    assert later and all(g["outcome"] in ("succeeded", "preempted") for g in later), (
        "planner respawned: the later goals must be driven to by the new planner, none failed (goals.csv after "
        "%.1f s: %s)" % (lost_at, [(g["sim_time_s"], g["outcome"], g["reason"]) for g in later]))
    rows = episode.timeseries()
    at_kill = max((r for r in rows if r["sim_time_s"] <= killed["sim_time_s"]), key=lambda r: r["sim_time_s"])
    assert rows[-1]["distance_m"] - at_kill["distance_m"] >= 2.0, (
        "planner respawned: the robot must drive on (%.1f m after the kill)" % (rows[-1]["distance_m"]
                                                                              - at_kill["distance_m"]))


def test_planner_killed_without_lockstep_fails_current_goal_and_goes_on(tmp_path):
    """sync:=false (free-running, the simulator at explore.launch's real_time_factor 10): the planner
    SIGKILLed while a goal is out; explore.launch respawns it. The goal it had ends without succeeding:
    failed with a reason in goals.csv (actionlib's LOST once the new planner's status lacks it, seed 7,
    or the navigator's progress timeout for a goal the old planner had not acknowledged, seed 3), or
    preempted when the navigator's frontier check cancels it first (its frontier mapped meanwhile, seen
    in a fresh-clone CI run). Then the run goes on with goals driven to by the new planner (not crashed)."""
    at = kill_time("planner_free_running", 10.0, 25.0)
    episode = FaultEpisode(tmp_path, time_limit=at + 150.0, died_grace_s=SHORT_GRACE_S, sync=False).start()
    killed = episode.kill("move_base", at, state="exploring")
    summary = episode.finish()
    assert summary["termination"] != "crashed", (
        "planner killed (sync:=false): expected the navigator to go on after the respawn, got crashed (%s)"
        % summary.get("crash_reason"))
    goals = episode.goals()
    table = [(g["sim_time_s"], g["outcome"], g["reason"]) for g in goals]
    # The goal out at the kill ends failed or preempted near it. Free-running, each node's clock is the
    # last /clock it received: under load the navigator's lags the injector's by a few simulated seconds
    # (a fresh-clone CI run beside a sweep: the goal out at the kill recorded LOST 1.9 s before the
    # injector's clock of the kill), so the window opens before the kill.
    window = [g for g in goals if killed["sim_time_s"] - CLOCK_SKEW_S <= float(g["sim_time_s"])
              <= killed["sim_time_s"] + 20.0]
    ended = [g for g in window if g["outcome"] in ("failed", "preempted")]
    assert ended, (
        "planner killed at %.1f s: the goal it had must end failed or preempted within [-%.0f, +20] s of it "
        "(goals.csv: %s)" % (killed["sim_time_s"], CLOCK_SKEW_S, table))
    lost = ended[0]
    print("fault suite: free-running, the goal out at the kill ended %s at %s s: %s" % (
        lost["outcome"], lost["sim_time_s"], lost["reason"]))
    if lost["outcome"] == "failed":
        assert lost["reason"], "the failed goal must say why (goals.csv reason)"
    lost_at = float(lost["sim_time_s"])
    later = [g for g in goals if float(g["sim_time_s"]) > lost_at]
    assert later and any(g["outcome"] == "succeeded" for g in later), (
        "planner respawned: later goals must be driven to by the new planner (goals.csv after %.1f s: %s)"
        % (lost_at, [(g["sim_time_s"], g["outcome"], g["reason"]) for g in later]))
    rows = episode.timeseries()
    at_kill = max((r for r in rows if r["sim_time_s"] <= killed["sim_time_s"]), key=lambda r: r["sim_time_s"])
    assert rows[-1]["distance_m"] - at_kill["distance_m"] >= 2.0, (
        "planner respawned: the robot must drive on (%.1f m after the kill)" % (rows[-1]["distance_m"]
                                                                              - at_kill["distance_m"]))


def _crash_case(tmp_path, node, case):
    at = kill_time(case, 10.0, 25.0)
    episode = FaultEpisode(tmp_path, time_limit=at + 200.0).start()
    killed = episode.kill(node, at)
    deadline = killed["wall_time"] + CRASH_WITHIN_S
    while episode.summary_on_disk() is None and time.time() < deadline:
        time.sleep(0.1)
    on_disk = episode.summary_on_disk()
    assert on_disk is not None, "%s killed: summary.json must be written within %.0f s of wall time" % (
        node, CRASH_WITHIN_S)
    summary = episode.finish(timeout_s=60.0)
    assert summary["termination"] == "crashed", "%s killed: the episode must end as crashed, got %s" % (
        node, summary["termination"])
    assert node in summary.get("crash_reason", ""), "the crash reason must name %s: %r" % (
        node, summary.get("crash_reason"))
    check_rows_up_to(episode, killed, summary)
    return summary


def test_grid_slam_killed_ends_the_episode_as_crashed(tmp_path):
    """grid_slam SIGKILLed: no map can grow any more; the launch ends (required node) and the episode
    is `crashed` within 30 s, with summary.json, timeseries.csv and goals.csv up to the kill."""
    _crash_case(tmp_path, "grid_slam", "grid_slam")


def test_simulator_killed_ends_the_episode_as_crashed(tmp_path):
    """The simulator SIGKILLed: the clock stops; the launch ends (required node) and the episode is
    `crashed` within 30 s, with summary.json, timeseries.csv and goals.csv up to the kill."""
    _crash_case(tmp_path, "simulator", "simulator")


def test_navigator_killed_the_runner_marks_crashed_and_keeps_rows(tmp_path):
    """The navigator SIGKILLed (it writes nothing more): the runner marks the episode `crashed` and
    keeps every timeseries.csv / goals.csv row the navigator had written."""
    at = kill_time("navigator", 10.0, 25.0)
    episode = FaultEpisode(tmp_path, time_limit=at + 200.0).start()
    killed = episode.kill("navigator", at)
    summary = episode.finish(timeout_s=90.0)
    assert summary["termination"] == "crashed", "navigator killed: the runner must mark the episode crashed"
    assert "navigator" in summary.get("crash_reason", ""), summary.get("crash_reason")
    assert time.time() - killed["wall_time"] < 90.0
    # A navigator killed writes no last row: the goal it had out has none either.
    check_rows_up_to(episode, killed, summary, goal_out_recorded=False)
    assert summary["goals_selected"] == int(episode.timeseries()[-1]["goals_selected"])
