"""Runs whose lockstep handshake broke (summary.json `lockstep.scans_dropped`, `lockstep.watchdog_timeouts`;
stage_like_sim doc/lockstep.md), which the report flags.

In lockstep every scan the simulator announced is integrated or skipped by grid_slam's motion gate, and
no stage of a step times out. A dropped scan or a watchdog expiry means some node went on without an
input of its step: the run no longer is the deterministic run of its seed, and may end early (a run
that lost its odometry transforms fails every later goal). Such runs stay in every comparison; the
report lists them so a reader can weigh them. Runs without lockstep fields (free-running, or summaries
written before them) are not judged."""

MARKER = "⚠"


def _count(value):
    try:
        return int(float(value))
    except (TypeError, ValueError):
        return 0


def counts(summary):
    """(scans_dropped, watchdog_timeouts) of a summary; None when it has no lockstep fields."""
    lockstep = summary.get("lockstep")
    if not isinstance(lockstep, dict):
        return None
    return _count(lockstep.get("scans_dropped")), _count(lockstep.get("watchdog_timeouts"))


def broken(row):
    """True when the run dropped a scan or its watchdog expired."""
    dropped, timeouts = row.get("lockstep_scans_dropped") or 0, row.get("lockstep_watchdog_timeouts") or 0
    return _count(dropped) > 0 or _count(timeouts) > 0


def flagged_lines(rows, listed=10):
    """The report's lines at the top for the broken runs ([] when none)."""
    bad = [r for r in rows if broken(r)]
    if not bad:
        return []
    out = ["**%s Lockstep broken** in %d of %d runs: a node went on without an input of its step (dropped "
           "scans or watchdog expiries), so these runs are not the reproducible runs of their seeds; they are "
           "kept in every comparison." % (MARKER, len(bad), len(rows)), ""]
    for row in bad[:listed]:
        out.append("- %s `%s`: %d scans dropped, %d watchdog expiries (%s at %.1f %%)" % (
            MARKER, row["episode_dir"], _count(row.get("lockstep_scans_dropped")),
            _count(row.get("lockstep_watchdog_timeouts")), row.get("termination"),
            float(row.get("explored_pct") or 0.0)))
    if len(bad) > listed:
        out.append("- … and %d more" % (len(bad) - listed))
    return out + [""]
