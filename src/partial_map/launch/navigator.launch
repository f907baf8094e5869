<launch>
  <!-- The navigator (thesis §5.3): goal loop, failures, termination, metrics, /exploration/status. -->
  <arg name="strategy" default="layout"/>
  <arg name="alpha" default="0.5"/>
  <arg name="world" default="" doc="world name written to summary.json"/>
  <arg name="seed" default="0"/>
  <arg name="sync" default="true" doc="pause the simulator while a goal is computed"/>
  <arg name="time_limit" default="0" doc="simulated seconds, 0 = none"/>
  <arg name="results_dir" default="" doc="where summary.json / timeseries.csv go; empty = nowhere"/>
  <arg name="required" default="true" doc="end the whole launch when the navigator finishes"/>
  <arg name="lockstep" default="false" doc="the last stage of the simulator's lockstep steps (stage_like_sim README 'Lockstep')"/>
  <arg name="profile" default="default" doc="default | thesis goal handling: config/profiles/PROFILE/navigator.yaml"/>
  <arg name="return_to_start" default="false" doc="drive back to the start pose when the exploration ends"/>
  <node pkg="partial_map" type="navigator" name="navigator" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find partial_map)/config/navigator.yaml"/>
    <rosparam command="load" file="$(find partial_map)/config/profiles/$(arg profile)/navigator.yaml"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="alpha" value="$(arg alpha)"/>
    <param name="world" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="sync" value="$(arg sync)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="shutdown_when_done" value="$(arg required)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="return_to_start" value="$(arg return_to_start)"/>
  </node>
</launch>
