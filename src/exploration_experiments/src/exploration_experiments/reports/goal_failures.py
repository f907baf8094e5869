"""Why goals failed: the reason column of every episode's goals.csv, grouped into the planner's
abort kinds, so a report shows whether failures are frontiers that became walls (thesis §6.4) or
something the stack could fix."""
import collections
import os

from exploration_experiments.reports.goal_outcomes import read_goals

# (substring of the planner's / navigator's text, category) in the order they are tried.
CATEGORIES = (
    ("inside a known obstacle and no free cell", "goal became a wall"),
    ("closer to an obstacle than the robot radius", "goal next to a wall"),
    ("no path from", "no path"),
    ("no progress", "no progress"),
    ("not reached within the goal timeout", "navigator timeout"),
    ("outside the costmap", "goal outside the map"),
    ("the robot at", "robot inside an obstacle"),
)
UNRECORDED = "not recorded"  # goals.csv written before the reason column existed


def categorize(reason):
    text = (reason or "").strip()
    if not text:
        return UNRECORDED
    for needle, category in CATEGORIES:
        if needle in text:
            return category
    return "other: " + text.split(":", 1)[-1].strip()[:60]


def read_failures(episode_dir):
    """Reasons of the failed goals of one episode; [] when goals.csv is missing or unreadable."""
    return [row.get("reason") or "" for row in read_goals(episode_dir) if row.get("outcome") == "failed"]


def count_by_strategy(out_dir, rows):
    """{strategy: Counter(category -> failed goals)} over the episodes in `rows`."""
    counts = collections.defaultdict(collections.Counter)
    for row in rows:
        for reason in read_failures(os.path.join(out_dir, row["episode_dir"])):
            counts[row["strategy"]][categorize(reason)] += 1
    return counts
