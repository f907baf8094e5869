<launch>
  <!-- The whole stack for one exploration run: simulator + grid_slam + planner (stage_like_sim
       navigation.launch), map_analyzer's layout service, exploration and navigator, optionally rviz
       and a rosbag. Example:
         roslaunch launch/explore.launch world:=small strategy:=layout_es rviz:=true -->
  <arg name="world" default="default"
       doc="bundled world name (worlds/NAME/NAME.world), or a Stage .world / map_server .yaml path"/>
  <arg name="strategy" default="layout_es" doc="nearest | nbv | nbv_exp | layout | layout_es | nbv_es (nbv goals, layout early stop) | layout_gain (nbv gain + room area) | layout_room_first (the robot's partial room first)"/>
  <arg name="alpha" default="0.5" doc="criteria weight of Eq. 4.1"/>
  <arg name="distance_metric" default="path" doc="d of Eq. 4.1: path | euclidean (thesis §4.2.4)"/>
  <arg name="layout_scoring" default="weighted" doc="layout_gain / layout_room_first utility: weighted (Eq. 4.1 with alpha) | exp (gain * exp(-nbv_exp_lambda * L), as nbv_exp)"/>
  <arg name="goal_clearance" default="0.3" doc="m: candidates closer to a wall move to the nearest cell this far from one; 0 = Algorithm 3's middle cell"/>
  <arg name="es_open_frontier_length" default="0" doc="m: layout_es / nbv_es do not stop while a frontier this long is tied to no partial room; 0 = doc/thesis_choices.md item 5 as written"/>
  <arg name="profile" default="default"
       doc="default: frontier rules and goal handling of doc/measurements/2026-12-18-exploration-tail.md (small / unreachable / explored frontiers dropped, preemption confirmed on a second map, progress timeout); thesis: every frontier is a goal, goals preempted at once and failed after 180 s (config/profiles/PROFILE/)"/>
  <arg name="seed" default="0" doc="simulator noise seed"/>
  <arg name="loop_closure" default="true" doc="grid_slam closes loops (pose graph + re-render); false = scan matching only"/>
  <arg name="sync" default="true" doc="lockstep (doc/interfaces.md): the clock advances a step only when grid_slam, the planner and the navigator are done with the previous one, and stands still while a goal / layout is computed; false = free-running (interactive)"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false" doc="rosbag of map, tf, scan, plans, markers, status into results_dir (not /clock: rosbag play --clock regenerates it)"/>
  <arg name="results_dir" default="" doc="summary.json, timeseries.csv, goals.csv (and the bag) go here"/>
  <arg name="time_limit" default="0" doc="simulated seconds, 0 = none"/>
  <arg name="start" default="" doc="X,Y,YAW start pose in the world frame (empty: the world file's pose)"/>
  <arg name="real_time_factor" default="10" doc="simulator speed-up, 0 = as fast as possible (with sync: as fast as the slowest node allows)"/>
  <arg name="layout_timeout" default="" doc="wall seconds before the layout call falls back to nbv; empty = 10, or 60 with sync (a timeout that fires under load would change the run)"/>
  <arg name="required" default="true" doc="end the launch when the navigator finishes"/>
  <arg name="return_to_start" default="false" doc="drive back to the start pose when the exploration ends (no_frontiers / early_stop) before writing the results"/>

  <arg name="world_path" value="$(eval arg('world') if ('/' in arg('world') or arg('world').endswith(('.world', '.yaml'))) else dirname() + '/../worlds/' + arg('world') + '/' + arg('world') + '.world')"/>
  <arg name="world_name" value="$(eval arg('world').split('/')[-1].rsplit('.', 1)[0])"/>
  <arg name="bag_path" value="$(eval (arg('results_dir') or '.') + '/explore.bag')"/>
  <arg name="uses_layout" value="$(eval arg('strategy') in ('layout', 'layout_es', 'nbv_es', 'layout_gain', 'layout_room_first'))"/>
  <arg name="lockstep" value="$(eval str(arg('sync')).lower() in ('true', '1'))"/>
  <arg name="layout_timeout_s" value="$(eval arg('layout_timeout') or ('60' if str(arg('lockstep')).lower() == 'true' else '10'))"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find stage_like_sim)/launch/navigation.launch">
    <arg name="world" value="$(arg world_path)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="start_pose" value="$(arg start)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_consumers" value="{grid_slam: 0, move_base: 1, navigator: 2}"/>
    <!-- Failure behaviour (README of each package): a dead planner is restarted, a dead simulator or
         grid_slam ends the run as crashed. -->
    <arg name="respawn_planner" value="true"/>
  </include>

  <include if="$(arg uses_layout)" file="$(find map_analyzer)/launch/layout_service.launch"/>

  <include file="$(find partial_map)/launch/exploration.launch">
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="alpha" value="$(arg alpha)"/>
    <arg name="layout_timeout" value="$(arg layout_timeout_s)"/>
    <arg name="distance_metric" value="$(arg distance_metric)"/>
    <arg name="layout_scoring" value="$(arg layout_scoring)"/>
    <arg name="goal_clearance" value="$(arg goal_clearance)"/>
    <arg name="es_open_frontier_length" value="$(arg es_open_frontier_length)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="respawn" value="true"/>
  </include>

  <include file="$(find partial_map)/launch/navigator.launch">
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="alpha" value="$(arg alpha)"/>
    <arg name="world" value="$(arg world_name)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="sync" value="$(arg sync)"/>
    <arg name="time_limit" value="$(arg time_limit)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="required" value="$(arg required)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="return_to_start" value="$(arg return_to_start)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/explore.rviz"/>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag_path) /map /tf /tf_static /scan /odom /base_pose_ground_truth /move_base/plan /exploration/markers /map_analyzer/markers /exploration/status"/>
</launch>
