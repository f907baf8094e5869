# exploration node defaults (thesis §6.2; doc/interfaces.md). Every key is documented in the package README.
alpha: 0.5                 # criteria weight of Eq. 4.1
frontier_min_size: 3       # cells; smaller frontiers are SLAM noise
robot_radius: 0.2          # m, the lethal band of the path-distance costmap
inflation_radius: 0.4      # m, thesis §6.2
laser_range: 10.0          # m, visible-area gain range
nbv_samples: 5             # n view positions per candidate (nbv / nbv_exp / fallback gain)
nbv_sample_radius: 0.5     # m
nbv_rays: 0                # rays per position, 0 = one per cell at full range
nbv_threads: 2             # threads scoring candidates (same gains; the stack is paused in sync mode)
nbv_exp_lambda: 0.2        # 1/m, nbv_exp's A*exp(-lambda*L)
blacklist_radius: 0.5      # m around a failed goal
layout_service: /map_analyzer/predict_layout
layout_timeout: 10.0       # s wall; then the nbv gain is used (fallback)
goal_search_radius: 1.0    # m a candidate may move to reach goal_clearance (set by the launch arg)
goal_unknown_clearance: 0.3 # m the goal is preferably kept back from unknown cells (0 = off)
