"""What the soak prints per node from its memory samples: the RSS once the run has settled (the
first sample at or after `settled_s` simulated seconds; issue "Faults, bad input and soak": the first
10 simulated minutes are start-up), the maximum, the final value, and the growth from settled to
final and to the maximum in %."""


def node_figures(samples, settled_s=600.0, split_s=None):
    """samples: [(sim_time_s, {label: rss_kib})] in time order. Returns {label: dict} with keys
    settled_kib, settled_at_s, max_kib, final_kib, final_growth_pct, max_growth_pct (the growth keys
    None when the node had no sample after settled_s), and with split_s (the end of the exploration)
    split_kib (the last sample at or before it) and after_split_growth_pct (final against it): growth
    that stops with the exploration grew with the map."""
    labels = sorted({label for _, memory in samples for label in memory})
    out = {}
    for label in labels:
        series = [(t, memory[label]) for t, memory in samples if label in memory]
        settled = next(((t, kib) for t, kib in series if t >= settled_s), None)
        maximum = max(kib for _, kib in series)
        final = series[-1][1]
        figures = {"settled_at_s": None, "settled_kib": None, "max_kib": maximum, "final_kib": final,
                   "final_growth_pct": None, "max_growth_pct": None, "samples": len(series)}
        if settled is not None:
            after = [kib for t, kib in series if t >= settled[0]]
            figures.update(settled_at_s=settled[0], settled_kib=settled[1],
                           final_growth_pct=100.0 * (final - settled[1]) / settled[1],
                           max_growth_pct=100.0 * (max(after) - settled[1]) / settled[1])
        if split_s is not None:
            before = [kib for t, kib in series if t <= split_s]
            figures["split_kib"] = before[-1] if before else None
            figures["after_split_growth_pct"] = (100.0 * (final - before[-1]) / before[-1]) if before else None
        out[label] = figures
    return out


def within_bound(figures, bound_pct=10.0):
    """Labels whose RSS grew more than bound_pct % after settling (by the maximum after it)."""
    return sorted(label for label, f in figures.items()
                  if f["max_growth_pct"] is not None and f["max_growth_pct"] > bound_pct)
