"""How often a run's layout calls fell back to the *without L* gain (summary.json `fallbacks`,
`layout_calls`, `fallbacks_by_reason`), and the runs the report flags for it.

A fallback is a goal request scored without the layout (doc/thesis_choices.md item 3); a run where
more than FLAG_SHARE of the layout calls fell back compares *with L* less than its label says, so
the report lists it at the top with its reasons. Runs without layout calls have no share and are
never flagged."""

FLAG_SHARE = 0.05
LAYOUT_STRATEGIES = ("layout", "layout_es", "nbv_es")
# The reason of the fallbacks of a summary written before `fallbacks_by_reason` existed.
UNKNOWN_REASON = "unknown"
MARKER = "⚠"


def _count(value):
    """A count from summary.json or summary.csv (int, float or text), None when absent."""
    if value is None or value == "":
        return None
    try:
        return int(float(value))
    except (TypeError, ValueError):
        return None


def reasons(summary):
    """{reason key: count} of a summary's fallbacks; all under 'unknown' when the summary predates
    `fallbacks_by_reason`, {} without fallbacks."""
    by_reason = summary.get("fallbacks_by_reason")
    if isinstance(by_reason, dict):
        counts = {str(key): _count(value) for key, value in by_reason.items()}
        return {key: value for key, value in counts.items() if value}
    total = _count(summary.get("fallbacks"))
    return {UNKNOWN_REASON: total} if total else {}


def share(row):
    """fallbacks / layout_calls of a run; None without layout calls (or when a crashed run has no counts)."""
    calls = _count(row.get("layout_calls"))
    fallbacks = _count(row.get("fallbacks"))
    if not calls or fallbacks is None:
        return None
    return fallbacks / calls


def flagged(row):
    """True when more than FLAG_SHARE of the run's layout calls fell back."""
    value = share(row)
    return value is not None and value > FLAG_SHARE


def uses_layout(row):
    """A layout strategy's run, or any run that called the layout."""
    return row.get("strategy") in LAYOUT_STRATEGIES or bool(_count(row.get("layout_calls")))


def reasons_text(counts):
    """'layout_timeout 3, no_partial_room 1': most frequent first; '—' without fallbacks."""
    if not counts:
        return "—"
    ordered = sorted(counts.items(), key=lambda item: (-item[1], item[0]))
    return ", ".join("%s %d" % (key, value) for key, value in ordered)
