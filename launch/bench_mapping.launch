<!-- Throughput and latency of one robot's mapping pipeline (roam/SemanticCloud +
     roam/SemanticMapping in one process) on synthetic 640x480 frames at 0.2 m.
     roslaunch roam bench_mapping.launch   (prints clouds_per_s and mean_latency_ms) -->
<launch>
  <node pkg="roam" type="bench_mapping_node" name="bench_mapping_node" output="screen" required="true"/>
</launch>
