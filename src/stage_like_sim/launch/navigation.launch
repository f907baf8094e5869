<!-- Simulator + grid_slam + planner: the stand-in for a Stage + gmapping + move_base bring-up (doc/interfaces.md).
       roslaunch stage_like_sim navigation.launch world:=PATH [real_time_factor:=F] [seed:=N] [lockstep:=true]
     Ready for move_base goals (move_base_msgs/MoveBaseAction on /move_base) in the map frame.
     Parameters: doc/simulator.md, doc/grid_slam.md, doc/planner.md. -->
<launch>
  <arg name="world" doc="a Stage .world or a map_server .yaml"/>
  <arg name="real_time_factor" default="10" doc="simulated seconds per wall second; 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="random seed (odometry and laser noise)"/>
  <arg name="robot_radius" default="0.2" doc="disc footprint radius [m], shared by simulator and planner"/>
  <arg name="start_pose" default="" doc="x,y,yaw in the world frame; empty = the world's robot pose"/>
  <arg name="resolution" default="0.1" doc="grid_slam map resolution [m/cell]"/>
  <arg name="map_update_interval" default="1.0" doc="grid_slam republishes /map every this many sim seconds"/>
  <arg name="inflation_radius" default="0.4" doc="planner costmap inflation radius [m] (thesis §6.2)"/>
  <arg name="slam" default="true" doc="false = start no grid_slam (bring your own /map and map->odom)"/>
  <arg name="loop_closure" default="true" doc="grid_slam closes loops (pose graph + re-render); false = scan matching only"/>
  <arg name="rviz" default="false" doc="true = rviz with map, costmap, scan, plan and tf (2D Nav Goal sends goals)"/>
  <arg name="lockstep" default="false" doc="the clock waits at every step for grid_slam and the planner (README 'Lockstep'); real_time_factor:=0 then runs as fast as they allow"/>
  <arg name="lockstep_consumers" default="{grid_slam: 0, move_base: 1}" doc="lockstep consumers: {node name: stage}; explore.launch adds the navigator"/>
  <arg name="output" default="screen"/>
  <arg name="respawn_planner" default="false" doc="restart the planner when it dies (explore.launch: the navigator fails the goal it had and goes on)"/>

  <include file="$(find stage_like_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="robot_radius" value="$(arg robot_radius)"/>
    <arg name="start_pose" value="$(arg start_pose)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_consumers" value="$(arg lockstep_consumers)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <include if="$(arg slam)" file="$(find stage_like_sim)/launch/grid_slam.launch">
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="map_update_interval" value="$(arg map_update_interval)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="output" value="$(arg output)"/>
    <!-- Without it the rest would go on without a map: the simulator is required too (simulator.launch). -->
    <arg name="required" value="true"/>
  </include>

  <node pkg="stage_like_sim" type="planner" name="move_base" output="$(arg output)" respawn="$(arg respawn_planner)">
    <param name="robot_radius" value="$(arg robot_radius)"/>
    <param name="inflation_radius" value="$(arg inflation_radius)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find stage_like_sim)/config/navigation.rviz"/>
</launch>
