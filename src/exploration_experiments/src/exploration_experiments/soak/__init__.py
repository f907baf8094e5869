"""The soak benchmark's ROS-free parts: node memory from /proc, the figures, patrol goals, log sizes."""
