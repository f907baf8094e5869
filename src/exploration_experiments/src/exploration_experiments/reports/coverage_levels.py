"""Time and distance to fixed shares of the ground-truth free area (doc/matched_coverage.md).

Strategies end at different coverage (an early stop at 97 %, a time limit at 99.5 %), so comparing
end times rewards stopping short. What a user needs is the time and the distance a strategy takes
to map a fixed share of the building; explored % is the share of the reachable ground-truth free
cells known in /map (doc/interfaces.md, Measurements), so these levels are comparable across strategies and seeds.

A run that never reached a level is one of two kinds:
- *censored*: it was cut (time limit or crash) before getting there; its end time is a lower bound;
- *never*: it ended by itself (no frontiers left, or early stop) below the level; it will not get
  there at any time, so its time to that level is infinite.
"""
import math
from dataclasses import dataclass

DEFAULT_LEVELS = (80, 90, 95, 98, 99)
MEASURES = ("time", "distance")
REACHED_END = ("no_frontiers", "early_stop")   # the episode decided by itself that it was done
CENSORING = ("time_limit", "crashed")          # the episode was cut from outside

EXACT, CENSORED, NEVER = "exact", "censored", "never"


def parse_levels(text):
    """'80,90,95' -> (80.0, 90.0, 95.0), sorted; ValueError on anything outside (0, 100]."""
    try:
        levels = sorted({float(part) for part in str(text).split(",") if part.strip()})
    except ValueError:
        raise ValueError("--levels: comma-separated percentages expected, got %r" % text)
    if not levels or any(not 0.0 < level <= 100.0 for level in levels):
        raise ValueError("--levels: each level must lie in (0, 100], got %r" % text)
    return tuple(levels)


def level_name(level):
    """80.0 -> '80', 99.5 -> '99.5' (the column suffix of summary.csv)."""
    return "%g" % float(level)


def column(measure, level):
    """summary.csv column (doc/interfaces.md): time_to_<L> [s] or distance_to_<L> [m]."""
    return "%s_to_%s" % (measure, level_name(level))


def level_columns(levels):
    return tuple(column(measure, level) for level in levels for measure in MEASURES)


def reached_end(termination):
    return termination in REACHED_END


def censored(termination):
    return termination in CENSORING


def first_reach(rows, level):
    """(time, distance) of the first timeseries row at or above `level` %, or None."""
    for row in rows:
        if row["explored_pct"] >= level:
            return row["sim_time_s"], row["distance_m"]
    return None


def run_levels(rows, levels):
    """{column: value or None} for every level and measure of one run's timeseries rows."""
    out = {}
    for level in levels:
        hit = first_reach(rows, level)
        out[column("time", level)] = hit[0] if hit else None
        out[column("distance", level)] = hit[1] if hit else None
    return out


@dataclass(frozen=True)
class Observation:
    """One run's time (or distance) to one level: the value and what kind of value it is."""
    value: float      # exact value, a lower bound (censored), or inf (never)
    kind: str         # EXACT, CENSORED or NEVER

    @property
    def is_censored(self):
        return self.kind == CENSORED


def observe(row, measure, level):
    """The Observation of a summary.csv-like row (after run_levels) for one measure and level."""
    value = _number(row.get(column(measure, level)))
    if value is not None:
        return Observation(value, EXACT)
    if reached_end(row.get("termination")):
        return Observation(math.inf, NEVER)
    end = _number(row.get("sim_time_s" if measure == "time" else "distance_m"))
    return Observation(end if end is not None else 0.0, CENSORED)


def _number(value):
    if value is None or value == "":
        return None
    try:
        value = float(value)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None
