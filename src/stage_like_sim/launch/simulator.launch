<!-- The Stage stand-in alone: roslaunch stage_like_sim simulator.launch world:=PATH [real_time_factor:=F] [seed:=N]
     [lockstep:=true lockstep_consumers:="{grid_slam: 0, move_base: 1}"]
     Every parameter is documented in doc/simulator.md; lockstep in README.md "Lockstep". -->
<launch>
  <arg name="world" doc="a Stage .world or a map_server .yaml"/>
  <arg name="real_time_factor" default="10" doc="simulated seconds per wall second; 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="random seed (odometry and laser noise)"/>
  <arg name="robot_radius" default="0.2" doc="disc footprint radius [m]"/>
  <arg name="start_pose" default="" doc="x,y,yaw in the world frame; empty = the world's robot pose (required for .yaml)"/>
  <arg name="laser_name" default="" doc="ranger to publish on /scan; empty = the one with the most samples"/>
  <arg name="lockstep" default="false" doc="the clock waits at every step for the consumers' answers (README 'Lockstep')"/>
  <arg name="lockstep_consumers" default="{grid_slam: 0, move_base: 1}" doc="lockstep consumers: {node name: stage}"/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="stage_like_sim" type="simulator" name="simulator" output="$(arg output)" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="robot_radius" value="$(arg robot_radius)"/>
    <param name="start_pose" value="$(arg start_pose)" type="str"/>
    <param name="laser_name" value="$(arg laser_name)" type="str"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <rosparam if="$(arg lockstep)" param="lockstep_consumers" subst_value="true">$(arg lockstep_consumers)</rosparam>
  </node>
</launch>
