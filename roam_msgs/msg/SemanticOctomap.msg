# A semantic octree (DESIGN.md §3, semantic_octomap) as a binary blob, either the
# whole map or a delta against a version the receiver already has (Ch. 6).

# Stamp of the newest data in the map; frame_id is the map frame (e.g. "world").
std_msgs/Header header
# Id of the robot that built this map, e.g. "robot1" (its namespace without slashes).
string robot_id
# Monotonically increasing map version of robot_id; deltas are relative to a version.
uint64 map_version
# Edge length of a leaf voxel in metres.
float64 resolution
# K_s: the number of most likely classes stored per voxel (besides "others").
uint8 num_stored_classes
# Name and version of the binary codec that wrote data, e.g. "roam_semantic_v1".
string codec
# false: data holds the full map; true: only the voxels changed since a previous version.
bool is_delta
# roam/Consensus on a complete team graph: the delta is against the mean of every robot's
# map of the round before (roam_consensus TeamMeanMap), not against the sender's previous
# version alone (which the receiver must still hold). false for full maps.
bool is_predicted
# The body size the payload's codec header declares (its size after decompression);
# receivers drop a message where the two differ.
uint32 uncompressed_size
# The encoded (possibly compressed) tree, in the format named by codec.
uint8[] data
