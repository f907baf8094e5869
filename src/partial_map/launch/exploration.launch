<launch>
  <!-- The exploration node (thesis §4.2): /exploration/next_goal and /exploration/markers. -->
  <arg name="strategy" default="layout" doc="nearest | nbv | nbv_exp | layout | layout_es | nbv_es (nbv goals, layout early stop) | layout_gain (nbv gain + room area) | layout_room_first (the robot's partial room first)"/>
  <arg name="alpha" default="0.5" doc="criteria weight of Eq. 4.1"/>
  <arg name="layout_timeout" default="10.0" doc="seconds to wait for map_analyzer before the nbv fallback"/>
  <arg name="distance_metric" default="path" doc="d of Eq. 4.1: path | euclidean (thesis §4.2.4)"/>
  <arg name="layout_scoring" default="weighted" doc="layout_gain / layout_room_first utility: weighted (Eq. 4.1 with alpha) | exp (gain * exp(-nbv_exp_lambda * L), as nbv_exp)"/>
  <arg name="goal_clearance" default="0.3" doc="m: candidates closer to a wall move to the nearest cell this far from one; 0 = Algorithm 3's middle cell"/>
  <arg name="es_open_frontier_length" default="0" doc="m: layout_es / nbv_es do not stop while a frontier this long is tied to no partial room; 0 = doc/thesis_choices.md item 5 as written"/>
  <arg name="profile" default="default" doc="default (frontier rules on) | thesis (every frontier is a goal): config/profiles/PROFILE/exploration.yaml"/>
  <arg name="respawn" default="false" doc="restart the node when it dies (explore.launch: the navigator waits for it, doc/navigator.md)"/>
  <node pkg="partial_map" type="exploration" name="exploration" output="screen" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find partial_map)/config/exploration.yaml"/>
    <rosparam command="load" file="$(find partial_map)/config/profiles/$(arg profile)/exploration.yaml"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="alpha" value="$(arg alpha)"/>
    <param name="layout_timeout" value="$(arg layout_timeout)"/>
    <param name="distance_metric" value="$(arg distance_metric)"/>
    <param name="layout_scoring" value="$(arg layout_scoring)"/>
    <param name="goal_clearance" value="$(arg goal_clearance)"/>
    <param name="es_open_frontier_length" value="$(arg es_open_frontier_length)"/>
  </node>
</launch>
