<!-- Simulator + grid_slam + planner: the stand-in for a Stage + gmapping + move_base bring-up (SPEC §7).
       roslaunch stage_like_sim navigation.launch world:=PATH [real_time_factor:=F] [seed:=N]
     Ready for move_base goals (move_base_msgs/MoveBaseAction on /move_base) in the map frame.
     Parameters: doc/simulator.md, doc/grid_slam.md, doc/planner.md. -->
<launch>
  <arg name="world" doc="a Stage .world or a map_server .yaml"/>
  <arg name="real_time_factor" default="10" doc="simulated seconds per wall second; 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="random seed (odometry and laser noise)"/>
  <arg name="robot_radius" default="0.2" doc="disc footprint radius [m], shared by simulator and planner"/>
  <arg name="start_pose" default="" doc="x,y,yaw in the world frame; empty = the world's robot pose"/>
  <arg name="resolution" default="0.1" doc="grid_slam map resolution [m/cell]"/>
  <arg name="inflation_radius" default="0.4" doc="planner costmap inflation radius [m] (thesis §6.2)"/>
  <arg name="slam" default="true" doc="false = start no grid_slam (bring your own /map and map->odom)"/>
  <arg name="output" default="screen"/>

  <include file="$(find stage_like_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="robot_radius" value="$(arg robot_radius)"/>
    <arg name="start_pose" value="$(arg start_pose)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node if="$(arg slam)" pkg="stage_like_sim" type="grid_slam" name="grid_slam" output="$(arg output)">
    <param name="resolution" value="$(arg resolution)"/>
  </node>

  <node pkg="stage_like_sim" type="planner" name="move_base" output="$(arg output)">
    <param name="robot_radius" value="$(arg robot_radius)"/>
    <param name="inflation_radius" value="$(arg inflation_radius)"/>
  </node>
</launch>
