"""The commands that moved here from partial_map, by name, for the aliases partial_map keeps
(`rosrun partial_map experiment` etc., doc/interfaces.md: users' scripts call them)."""
import importlib
import sys

# command name -> the module whose main() the command runs (the scripts of scripts/ run the same)
MOVED_COMMANDS = {
    "experiment": "exploration_experiments.episodes.experiment_cli",
    "report": "exploration_experiments.reports.report_cli",
    "tail_breakdown": "exploration_experiments.reports.tail_breakdown",
    "map_snapshots": "exploration_experiments.episodes.ros_map_snapshots",
}


def moved_notice(name, old_package="partial_map"):
    return "rosrun %s %s: the command now lives in exploration_experiments: rosrun exploration_experiments %s" % (
        old_package, name, name)


def run_moved(name, old_package="partial_map"):
    """Say on stderr where command NAME lives now, then run it with this process's arguments.

    Returns the command's exit status (what its main() returns), so the alias exits as the command does."""
    print(moved_notice(name, old_package), file=sys.stderr, flush=True)
    return importlib.import_module(MOVED_COMMANDS[name]).main()
