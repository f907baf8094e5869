"""world_generator: seeded floor-plan generator, Stage world writer and map importers.

ROS-free: every module here works without a ROS master; the scripts in
``scripts/`` are thin command-line adapters around it.
"""
