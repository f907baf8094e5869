# grid_slam component: targets, install rules and tests (owned by the grid_slam work).
