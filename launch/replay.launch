<!-- Replay a recorded exploration run into rviz with the bundled configuration.
     roslaunch launch/replay.launch bag:=/abs/path/run.bag [rate:=2] [start:=30] [loop:=true] [gui:=false]
     The bag carries sim-time stamps; rosbag play -clock republishes /clock from them, so every
     node here runs with /use_sim_time (set before the nodes start, as they read it at start-up). -->
<launch>
  <arg name="bag" doc="recorded run (.bag, absolute path or relative to ROS_HOME)"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="start" default="0" doc="seconds into the bag to start from"/>
  <arg name="loop" default="false" doc="play the bag again and again"/>
  <arg name="keep_alive" default="true" doc="keep publishing latched topics (the last /map) after the end"/>
  <arg name="gui" default="true" doc="start rviz (false: play only, e.g. for another viewer)"/>
  <arg name="rviz_config" default="$(dirname)/rviz/explore.rviz" doc="rviz display configuration"/>

  <arg name="loop_flag" value="$(eval '--loop' if loop else '')"/>
  <arg name="keep_alive_flag" value="$(eval '--keep-alive' if keep_alive else '')"/>

  <param name="/use_sim_time" value="true"/>

  <!-- The bag's own /clock is not played back (recorded runs exclude it); clock comes from the message stamps. -->
  <node pkg="rosbag" type="play" name="replay_player" output="screen"
        args="--clock --rate=$(arg rate) --start=$(arg start) $(arg loop_flag) $(arg keep_alive_flag) $(arg bag)"/>
  <node if="$(arg gui)" pkg="rviz" type="rviz" name="replay_rviz" args="-d $(arg rviz_config)" required="true"/>
</launch>
