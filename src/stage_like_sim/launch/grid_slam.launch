<!-- The gmapping stand-in alone (the simulator or a bag provides /scan, tf odom->base_link and /clock):
     roslaunch stage_like_sim grid_slam.launch [resolution:=0.1] [map_update_interval:=1.0] [loop_closure:=true]
     Every parameter, topic and frame is documented in doc/grid_slam.md. -->
<launch>
  <arg name="resolution" default="0.1" doc="map resolution [m/cell]"/>
  <arg name="map_update_interval" default="1.0" doc="/map is republished (when changed) every this many sim seconds"/>
  <arg name="linear_update" default="0.2" doc="process a scan after this much travel [m]"/>
  <arg name="angular_update" default="0.2" doc="process a scan after this much rotation [rad]"/>
  <arg name="loop_closure" default="true" doc="close loops (pose graph + re-render); false = the scan-matching front end only"/>
  <arg name="lockstep" default="false" doc="a lockstep consumer of the simulator (README 'Lockstep')"/>
  <arg name="output" default="screen"/>
  <arg name="required" default="false" doc="end the whole launch when grid_slam dies (navigation.launch: a map that stopped growing cannot be explored)"/>

  <node pkg="stage_like_sim" type="grid_slam" name="grid_slam" output="$(arg output)" required="$(arg required)">
    <param name="resolution" value="$(arg resolution)"/>
    <param name="map_update_interval" value="$(arg map_update_interval)"/>
    <param name="linear_update" value="$(arg linear_update)"/>
    <param name="angular_update" value="$(arg angular_update)"/>
    <param name="loop_closure" value="$(arg loop_closure)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
</launch>
