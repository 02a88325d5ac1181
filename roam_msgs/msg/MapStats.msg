# Statistics of one robot's semantic map, published by roam/SemanticMapping with
# every map publication (at ~publish_rate).

# Stamp of the newest inserted cloud; frame_id is the map (world) frame.
std_msgs/Header header
# Robot that owns the map.
string robot_id
# Increases by one whenever the map changes.
uint64 map_version
# Leaf and inner node counts of the octree.
uint32 leaves
uint32 inner_nodes
# Memory used by the octree, including the class entries on the heap [bytes].
uint64 memory_bytes
# Sum of the voxels' Shannon entropies over their number (dissertation Sec. 6.6.2) [nats].
float64 normalised_entropy
# Clouds integrated into the map, and clouds dropped (bad fields, no transform, ...).
uint64 clouds_inserted
uint64 clouds_dropped
# Good clouds left out because their sensor pose was too close to the last integrated
# one (~keyframe_min_translation, ~keyframe_min_rotation).
uint64 clouds_not_keyframes
# Points skipped inside inserted clouds (NaN, out of bounds, class not in the palette).
uint64 points_skipped
# Time to integrate the last cloud, and the mean over all clouds [ms].
float64 last_insert_ms
float64 mean_insert_ms
# Mean time from a cloud's stamp to the end of its integration [ms].
float64 mean_latency_ms
