# simulator component: targets, install rules and tests (owned by the simulator work).
