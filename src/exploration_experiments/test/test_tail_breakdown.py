"""tail_breakdown's look back from a goal of the tail to when its frontier was first offered."""
from exploration_experiments.reports.tail_breakdown import first_seen


def test_first_seen_finds_the_earliest_offer_of_a_pocket_left_behind():
    def offer(t, frontiers):
        return {"type": "goal_request", "sim_time_s": t, "frontiers": frontiers}
    near = {"candidate": [5.0, 1.0], "path_m": 2.5, "dropped": ""}
    requests = [offer(0.0, [{"candidate": [20.0, 0.0], "path_m": 20.0, "dropped": ""}]),
                offer(10.0, [dict(near, path_m=6.0)]),
                offer(20.0, [near, {"candidate": [5.5, 1.0], "path_m": 1.0, "dropped": "little_unknown"}]),
                offer(300.0, [dict(near, path_m=30.0)])]
    # The goal chosen at 300 s, 0.5 m from the frontier first offered at 10 s, 2.5 m from the robot at 20 s;
    # the dropped one nearer still does not count, nor does the request at 300 s itself.
    assert first_seen(requests, 300.0, (5.0, 1.5)) == (10.0, 2.5)
    assert first_seen(requests, 300.0, (50.0, 50.0)) == (None, None)
