# navigator component: targets, install rules and tests.
