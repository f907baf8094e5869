# planner component: targets, install rules and tests (owned by the planner work).
