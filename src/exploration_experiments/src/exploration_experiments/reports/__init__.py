"""Reports and statistics over a results folder: coverage levels, paired matched-coverage comparison,
early-stop score, the report, its figures and tables, and the `report` / `tail_breakdown` commands
(doc/matched_coverage.md)."""
