"""The harness commands moved from partial_map to exploration_experiments; their old names stay (doc/interfaces.md:
users' scripts call `rosrun partial_map experiment` etc.). Through rosrun, as users call them: the alias
prints one line on stderr naming the new command, then behaves exactly as the new command (output, exit
status)."""
import importlib
import os
import subprocess

from exploration_experiments.moved_commands import MOVED_COMMANDS, moved_notice

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def rosrun(package, command, *args, cwd=None):
    return subprocess.run(["rosrun", package, command] + list(args), capture_output=True, text=True,
                          timeout=120, cwd=cwd, stdin=subprocess.DEVNULL)


def assert_same_as_new(command, *args, cwd=None):
    old = rosrun("partial_map", command, *args, cwd=cwd)
    new = rosrun("exploration_experiments", command, *args, cwd=cwd)
    notice, _, rest = old.stderr.partition("\n")
    assert notice == moved_notice(command)
    assert "rosrun exploration_experiments %s" % command in notice
    assert moved_notice(command) not in new.stderr
    assert (old.returncode, old.stdout, rest) == (new.returncode, new.stdout, new.stderr)
    return new


def test_every_alias_has_a_command_and_a_module():
    scripts = os.path.join(WS, "src", "partial_map", "scripts")
    aliases = sorted(f for f in os.listdir(scripts) if os.path.isfile(os.path.join(scripts, f)))
    assert aliases == sorted(MOVED_COMMANDS)
    for name in aliases:
        assert os.access(os.path.join(WS, "src", "exploration_experiments", "scripts", name), os.X_OK), name
        assert 'run_moved("%s")' % name in open(os.path.join(WS, "src", "partial_map", "scripts", name)).read()
        assert callable(importlib.import_module(MOVED_COMMANDS[name]).main), name


# Each call through rosrun takes seconds (the commands import numpy, scipy, dask): one call per behaviour.

def test_help_is_the_new_commands():
    assert "usage: experiment" in assert_same_as_new("experiment", "--help").stdout


def test_exit_status_is_the_new_commands(tmp_path):
    assert assert_same_as_new("report", str(tmp_path)).returncode == 2       # a folder without episodes


def test_tail_breakdown_reads_an_episode(tmp_path):
    """A two-goal episode: the alias prints the new command's table."""
    episode = tmp_path / "s0"
    episode.mkdir()
    (episode / "timeseries.csv").write_text("sim_time_s,distance_m,explored_pct,goals_selected,goals_failed\n"
                                            "0,0,0,0,0\n10,2,99.2,1,0\n20,5,99.6,2,0\n")
    columns = ("sim_time_s,x,y,outcome,reason,chosen_sim_time_s,chosen_explored_pct,frontier_cells,"
               "frontier_size_m,straight_distance_m,path_distance_m,gain,unknown_cells,unknown_pocket_cells,"
               "frontier_clearance_m,footprint_reachable,visible_unknown_m2")
    (episode / "goals.csv").write_text(columns + "\n10,1,1,succeeded,,5,99.1,4,0.4,2,2.5,1,2,2,0.3,1,0.2\n"
                                       "20,2,2,preempted,,12,99.3,6,0.6,3,3.5,1,30,120,0.3,1,0.8\n")
    (episode / "summary.json").write_text('{"world": "tiny", "sim_time_s": 20, "termination": "no_frontiers", '
                                          '"explored_pct": 99.6, "time_to_pct": {"99": 10}}')
    out = assert_same_as_new("tail_breakdown", str(episode), "--from", "99").stdout
    assert "2 of 2 goals chosen at >= 99 %" in out
    assert "hole" in out and "pocket" in out
