"""partial_map Python side: experiment runner, result aggregation and reports (thesis chapter 6)."""
