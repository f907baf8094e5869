"""Goal counts of one episode by how each goal ended (goals.csv `outcome`), and the goal failure
ratio under both definitions (doc/matched_coverage.md):

- failed / selected: thesis Eq. 6.1 and doc/interfaces.md, Measurements, the summary's `goal_failure_ratio`; its
  denominator includes the goals preempted because their frontier vanished on the way, which are
  most goals of a run;
- failed / ended: over the goals that ran to an outcome (succeeded or failed, timeouts included
  as failures), which is what a user reads as "how often does a goal fail".
"""
import csv
import os

GOALS_FILE = "goals.csv"


def read_goals(episode_dir):
    """The rows of an episode's goals.csv as dicts (the one reader of that file), [] when it is
    missing or unreadable."""
    try:
        with open(os.path.join(episode_dir, GOALS_FILE), newline="") as handle:
            return list(csv.DictReader(handle))
    except (OSError, csv.Error, UnicodeDecodeError):
        return []


def counts(summary, episode_dir):
    """goals_preempted, goals_succeeded, goals_ended, goal_failure_ratio_ended of one episode.

    The summary's own counts win (the navigator writes goals_preempted / goals_succeeded); older
    episodes are counted from goals.csv. goals_failed always comes from the summary, as in Eq. 6.1.
    """
    outcomes = [(row.get("outcome") or "").strip() for row in read_goals(episode_dir)]
    preempted = summary.get("goals_preempted")
    succeeded = summary.get("goals_succeeded")
    if preempted is None:
        preempted = sum(o == "preempted" for o in outcomes)
    if succeeded is None:
        succeeded = sum(o == "succeeded" for o in outcomes)
    failed = int(summary.get("goals_failed") or 0)
    ended = int(succeeded) + failed
    return {"goals_preempted": int(preempted), "goals_succeeded": int(succeeded), "goals_ended": ended,
            "goal_failure_ratio_ended": (failed / ended) if ended else 0.0}
