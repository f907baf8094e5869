"""The oracle bound of the report (doc/experiments.md "Oracle bound"): the ground-truth grid of a world,
shortest paths on it, viewpoint visibility and set cover, and a short tour through the viewpoints."""
