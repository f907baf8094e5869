"""Shortest paths and tours on a ground-truth grid (ROS-free): the oracle bound of the experiment harness
and the SLAM evaluation's coverage drive both plan on these."""
