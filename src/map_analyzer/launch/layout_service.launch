<launch>
  <!-- The layout service of thesis §4.3: /map_analyzer/predict_layout and /map_analyzer/markers. -->
  <arg name="params" default="$(find map_analyzer)/config/layout_params.yaml" doc="YAML of layout parameters (README)"/>
  <arg name="output" default="screen"/>
  <node pkg="map_analyzer" type="layout_service" name="map_analyzer" output="$(arg output)">
    <rosparam command="load" file="$(arg params)"/>
  </node>
</launch>
