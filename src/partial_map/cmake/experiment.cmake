# experiment component: targets, install rules and tests.
