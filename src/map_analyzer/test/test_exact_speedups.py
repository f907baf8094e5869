"""Vectorised replacements of Python loops (issue 23) compute exactly what the loops did."""
import numpy as np
import pytest

from map_analyzer.representative_lines import _group_medians


@pytest.mark.parametrize("seed", range(6))
def test_group_medians_are_numpys(seed):
    rng = np.random.default_rng(seed)
    sizes = rng.integers(0, 9, 40)
    values = np.round(rng.uniform(0, 0.5, sizes.sum()), 2)  # ties, as extents in half cells have
    bounds = np.cumsum(sizes)[:-1]
    ref = np.array([np.median(x) if x.size else 0.0 for x in np.split(values, bounds)])
    assert np.array_equal(_group_medians(values, sizes), ref)
