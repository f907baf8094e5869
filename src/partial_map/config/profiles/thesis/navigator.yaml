# profile:=thesis: the goal handling before the frontier rules (goals kept until reached or their
# frontier is seen to vanish, failed after a fixed time).
goal_frontier_slack: -1.0
preempt_confirmations: 1
progress_timeout: 0.0
progress_distance: 0.5
goal_timeout: 180.0
