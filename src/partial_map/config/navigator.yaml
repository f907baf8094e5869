# navigator node defaults. Every key is documented in the package README.
sample_period: 1.0           # s (sim) between timeseries rows / status messages
replan_period: 5.0           # s (sim) between asynchronous goal requests while driving
same_goal_radius: 0.5        # m; a new goal this close to the current one is the same target
max_goal_repeats: 2          # a goal reached this often within same_goal_radius is blacklisted (0 = never)
preempt_explored_goals: true # switch goal when the current goal's frontier vanished while driving
max_request_failures: 20     # consecutive failed next_goal calls before termination "crashed"
move_base_lost_timeout: 10.0 # s wall without the move_base action server before termination "crashed"
ground_truth_wait: 20.0      # s wall to wait for /simulator/ground_truth before running without it
layout_service: /map_analyzer/predict_layout
layout_service_wait: 60.0    # s wall to wait for it (layout strategies only) before starting anyway
map_frame: map
robot_frame: base_link
