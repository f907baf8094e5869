# exploration component: targets, install rules and tests.
