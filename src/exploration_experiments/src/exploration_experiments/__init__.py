"""The experiment harness of thesis chapter 6: running exploration episodes (`episodes`), their reports
and statistics (`reports`) and the full-map oracle bound (`oracle`)."""
