<!-- test_real_roslaunch.py: the same arguments as launch/explore.launch, one fake navigator node. -->
<launch>
  <arg name="world"/>
  <arg name="strategy"/>
  <arg name="alpha"/>
  <arg name="seed"/>
  <arg name="results_dir"/>
  <arg name="time_limit"/>
  <arg name="sync"/>
  <arg name="start" default=""/>
  <node pkg="exploration_experiments" type="fake_navigator" name="navigator" required="true" output="screen">
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="world" value="$(arg world)"/>
    <param name="alpha" value="$(arg alpha)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
