"""Running exploration episodes: the episode matrix, one isolated ROS graph per episode, the local and
Dask schedulers, result files and the `experiment` command (doc/experiments.md)."""
