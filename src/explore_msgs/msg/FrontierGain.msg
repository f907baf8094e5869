# Evaluation of one frontier by a strategy (thesis §4.2.4, Eq. 4.1).
uint32 frontier_id
# Expected information gain i [m^2] (unknown area the frontier leads to).
float64 gain
# Path length d from the robot to the candidate location [m]; negative when
# not computed.
float64 distance
# Utility u = alpha * d~ + (1 - alpha) * i~ (doc/thesis_choices.md item 1), or the strategy's
# own score; higher is better.
float64 utility
# False when the strategy did not evaluate this frontier (e.g. *with L* skips
# frontiers not tied to a partial room).
bool evaluated
