# The quality of one robot's map against the simulator's ground truth (roam_sim
# ground_truth_metrics.h; dissertation Fig. 4.8b, Sec. 6.6.2), published by
# roam/GroundTruthMetrics for every map it evaluates.

# Stamp and frame of the evaluated map (its semantic_octomap header).
std_msgs/Header header
# Robot whose map this is (the topic's robot id).
string robot_id
# map_version of the evaluated map.
uint64 map_version
# Voxel edge of the map, at which it was evaluated [m].
float64 resolution
# Known voxels / observable voxels of the evaluation box (free space and solid surfaces).
float64 volume_coverage
# Covered ground columns / ground columns (columns with an observable voxel in the ground band).
float64 ground_coverage
# Mean Shannon entropy of the map's voxels (Sec. 6.6.2) [nats].
float64 normalised_entropy
# The counts the coverages are made of.
uint64 observable_voxels
uint64 known_voxels
uint64 surface_voxels
uint64 ground_columns
uint64 covered_columns
# Wall time to decode and evaluate the map [ms].
float64 evaluation_ms
# Per class id (sorted), of the most likely class of occupied voxels, within the
# evaluation's class tolerance (roam_sim/ground_truth_metrics.h): precision =
# true_positives / predicted, recall = recalled / actual (0 when the denominator is 0).
# All seven arrays have the same length.
uint16[] class_ids
float64[] precision
float64[] recall
uint64[] true_positives
uint64[] predicted
uint64[] actual
uint64[] recalled
