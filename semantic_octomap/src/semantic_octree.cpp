#include "semantic_octomap/semantic_octree.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "semantic_octomap/byte_io.h"
#include "semantic_octomap/morton.h"

namespace roam {
namespace {

constexpr uint32_t kParameterMagic = 0x544f5352;  // "RSOT"
constexpr uint16_t kParameterVersion = 1;

}  // namespace

void SemanticOcTreeOptions::validate() const {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("SemanticOcTreeOptions: resolution must be positive");
  SemanticModel::make(sensor_model, palette.size(), num_stored_classes);
}

SemanticOcTree::StaticMemberInitializer SemanticOcTree::semantic_octree_member_init_;

SemanticOcTree::StaticMemberInitializer::StaticMemberInitializer() {
  SemanticOcTree* tree = new SemanticOcTree(0.1);
  tree->clearKeyRays();
  octomap::AbstractOcTree::registerTreeType(tree);
}

SemanticOcTree::SemanticOcTree(double resolution)
    : SemanticOcTree([resolution] {
        SemanticOcTreeOptions o;
        o.resolution = resolution;
        return o;
      }()) {}

SemanticOcTree::SemanticOcTree(const SemanticOcTreeOptions& options)
    : octomap::OccupancyOcTreeBase<SemanticOcTreeNode>(options.resolution) {
  semantic_octree_member_init_.ensureLinking();
  setOptions(options);
}

void SemanticOcTree::setOptions(const SemanticOcTreeOptions& options) {
  if (root != nullptr)
    throw std::logic_error("SemanticOcTree::setOptions: the tree is not empty (clear() it first)");
  options.validate();
  options_ = options;
  model_ = SemanticModel::make(options.sensor_model, options.palette.size(), options.num_stored_classes);
  prior_ = SemanticLogOdds(options.sensor_model.priorLogOdds());
  if (options.resolution != resolution) setResolution(options.resolution);
  // Keep OctoMap's own parameters coherent for its queries and early aborts.
  const SemanticSensorModel& s = options.sensor_model;
  setClampingThresMin(1.0 / (1.0 + std::exp(-s.clamp_min)));
  setClampingThresMax(1.0 / (1.0 + std::exp(-s.clamp_max)));
  setProbMiss(s.prob_miss);
  setProbHit(s.prob_hit);
}

void SemanticOcTree::integrateMiss(const octomap::OcTreeKey& key) {
  std::vector<VoxelObservation> one{{mortonCode(key), kFreeClassId, false, {}}};
  integrateObservations(one);
}

void SemanticOcTree::integrateHit(const octomap::OcTreeKey& key, uint16_t class_id) {
  std::vector<VoxelObservation> one{{mortonCode(key), class_id, false, {}}};
  integrateObservations(one);
}

void SemanticOcTree::integrateObservations(std::vector<VoxelObservation>& observations) {
  if (observations.empty()) return;
  sortByMorton(observations);
  const bool created_root = ensureRoot();
  integrateRange(root, created_root, 0, observations.data(), observations.data() + observations.size());
}

void SemanticOcTree::sortByMorton(std::vector<VoxelObservation>& observations) {
  // Codes have 48 bits: three stable counting-sort passes of 16 bits each (LSD radix
  // sort) beat a comparison sort on the tens of thousands of voxels of a frame.
  if (observations.size() < 1024) {
    std::sort(observations.begin(), observations.end(),
              [](const VoxelObservation& a, const VoxelObservation& b) { return a.morton < b.morton; });
    return;
  }
  sort_scratch_.resize(observations.size());
  std::vector<uint32_t> counts(1u << 16);
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 16 * pass;
    std::fill(counts.begin(), counts.end(), 0);
    for (const VoxelObservation& o : observations) ++counts[(o.morton >> shift) & 0xffff];
    uint32_t offset = 0;
    for (uint32_t& c : counts) {
      const uint32_t n = c;
      c = offset;
      offset += n;
    }
    for (const VoxelObservation& o : observations) sort_scratch_[counts[(o.morton >> shift) & 0xffff]++] = o;
    observations.swap(sort_scratch_);
  }
}

bool SemanticOcTree::ensureRoot() {
  size_changed = true;
  if (root != nullptr) return false;
  root = new SemanticOcTreeNode();
  root->setSemantics(prior_);
  ++tree_size;
  return true;
}

void SemanticOcTree::applyObservation(SemanticOcTreeNode* leaf, const VoxelObservation& obs) const {
  if (obs.class_id == kFreeClassId) {
    leaf->integrateMiss(model_);
    return;
  }
  leaf->integrateHit(obs.class_id, model_);
  if (obs.has_colour) leaf->averageColour(obs.colour);
}

void SemanticOcTree::integrateRange(SemanticOcTreeNode* node, bool just_created, unsigned depth,
                                    VoxelObservation* begin, VoxelObservation* end) {
  if (depth == tree_depth) {
    for (VoxelObservation* o = begin; o != end; ++o) applyObservation(node, *o);
    return;
  }
  if (!nodeHasChildren(node) && !just_created) {
    // A pruned leaf covers these voxels. As OctoMap's early abort: when only misses
    // arrive and they cannot change it (saturated free space), leave it pruned.
    bool only_misses = true;
    for (VoxelObservation* o = begin; o != end && only_misses; ++o) only_misses = o->class_id == kFreeClassId;
    if (only_misses) {
      SemanticLogOdds after = node->semantics();
      after.integrateMiss(model_);
      if (after == node->semantics()) return;
    }
    expandNode(node);
  }
  const unsigned shift = 3 * (tree_depth - 1 - depth);
  for (VoxelObservation* group = begin; group != end;) {
    const unsigned pos = (group->morton >> shift) & 7;
    VoxelObservation* group_end = group + 1;
    while (group_end != end && ((group_end->morton >> shift) & 7) == pos) ++group_end;
    bool created = false;
    if (!nodeChildExists(node, pos)) {
      createNodeChild(node, pos)->setSemantics(prior_);
      created = true;
    }
    integrateRange(getNodeChild(node, pos), created, depth + 1, group, group_end);
    group = group_end;
  }
  if (!pruneNode(node)) fuseChildren(node);
}

void SemanticOcTree::fuseChildren(SemanticOcTreeNode* node) const {
  const SemanticLogOdds* children[8];
  int n = 0;
  float max_value = -std::numeric_limits<float>::max();
  int colour_sum[3] = {0, 0, 0}, colours = 0;
  for (unsigned i = 0; i < 8; ++i) {
    if (!nodeChildExists(node, i)) continue;
    const SemanticOcTreeNode* child = getNodeChild(node, i);
    children[n++] = &child->semantics();
    max_value = std::max(max_value, child->getLogOdds());
    if (child->isColourSet()) {
      colour_sum[0] += child->colour().r;
      colour_sum[1] += child->colour().g;
      colour_sum[2] += child->colour().b;
      ++colours;
    }
  }
  if (n == 0) return;
  node->setSemantics(SemanticLogOdds::fuse(children, n, model_));
  // Inner occupancy stays OctoMap's maximum over the children (see the node class).
  node->setLogOdds(max_value);
  if (colours)
    node->setColour({static_cast<uint8_t>(colour_sum[0] / colours), static_cast<uint8_t>(colour_sum[1] / colours),
                     static_cast<uint8_t>(colour_sum[2] / colours)});
}

void SemanticOcTree::updateInnerOccupancy() {
  if (root) updateInnerRecurs(root, 0);
}

void SemanticOcTree::updateInnerRecurs(SemanticOcTreeNode* node, unsigned depth) {
  if (!nodeHasChildren(node)) return;
  if (depth < tree_depth)
    for (unsigned i = 0; i < 8; ++i)
      if (nodeChildExists(node, i)) updateInnerRecurs(getNodeChild(node, i), depth + 1);
  fuseChildren(node);
}

size_t SemanticOcTree::clearToFree(const octomap::point3d& min, const octomap::point3d& max) {
  if (root == nullptr) return 0;
  size_changed = true;
  return clearRecurs(root, 0, octomap::point3d(0, 0, 0), min, max);
}

size_t SemanticOcTree::clearRecurs(SemanticOcTreeNode* node, unsigned depth, const octomap::point3d& centre,
                                   const octomap::point3d& min, const octomap::point3d& max) {
  const float half = static_cast<float>(getNodeSize(depth) / 2.0);
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    if (centre(a) + half <= min(a) || centre(a) - half >= max(a)) return 0;  // disjoint
    inside = inside && centre(a) - half >= min(a) && centre(a) + half <= max(a);
  }
  if (depth == tree_depth) {
    // A finest voxel on the border counts as inside when its centre is.
    inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && centre(a) >= min(a) && centre(a) <= max(a);
  }
  if (inside) {
    deleteDescendants(node);
    node->setSemantics(SemanticLogOdds(model_.clamp_min));
    return 1;
  }
  if (depth == tree_depth) return 0;
  if (!nodeHasChildren(node)) expandNode(node);
  size_t cleared = 0;
  const float quarter = half / 2.0f;
  for (unsigned i = 0; i < 8; ++i) {
    if (!nodeChildExists(node, i)) continue;
    const octomap::point3d child(centre.x() + (i & 1 ? quarter : -quarter), centre.y() + (i & 2 ? quarter : -quarter),
                                 centre.z() + (i & 4 ? quarter : -quarter));
    cleared += clearRecurs(getNodeChild(node, i), depth + 1, child, min, max);
  }
  if (!pruneNode(node)) fuseChildren(node);
  return cleared;
}

bool SemanticOcTree::isNodeCollapsible(const SemanticOcTreeNode* node) const {
  // Sec. 3.4: 8 children, none with children, all with equal multi-class log-odds.
  if (!nodeChildExists(node, 0)) return false;
  const SemanticOcTreeNode* first = getNodeChild(node, 0);
  if (nodeHasChildren(first)) return false;
  for (unsigned i = 1; i < 8; ++i) {
    if (!nodeChildExists(node, i)) return false;
    const SemanticOcTreeNode* child = getNodeChild(node, i);
    if (nodeHasChildren(child) || child->getValue() != first->getValue() ||
        child->semantics() != first->semantics())
      return false;
  }
  return true;
}

size_t SemanticOcTree::memoryUsage() const {
  size_t heap = 0;
  for (auto it = begin_tree(), end = end_tree(); it != end; ++it) {
    const size_t bytes = it->semantics().heapBytes();
    // Entries plus the allocator's per-block header (16 bytes on glibc x86-64).
    if (bytes) heap += bytes + 16;
  }
  return octomap::OccupancyOcTreeBase<SemanticOcTreeNode>::memoryUsage() + heap;
}

void SemanticOcTree::updateNodeLogOdds(SemanticOcTreeNode* node, const float& update) const {
  SemanticLogOdds shifted = node->semantics();
  ClassLogOdds entries[SemanticModel::kMaxStoredClasses];
  int n = 0;
  const float lo = model_.clamp_min, hi = model_.clamp_max;
  for (const ClassLogOdds& e : shifted) entries[n++] = {e.class_id, std::min(hi, std::max(lo, e.log_odds + update))};
  float others = shifted.others();
  if (others != SemanticLogOdds::kEmpty) others = std::min(hi, std::max(lo, others + update));
  shifted.assign(entries, n, others);
  node->setSemantics(std::move(shifted));
}

void SemanticOcTree::validateSemantics(const SemanticLogOdds& s, const std::string& what) const {
  if (s.size() > model_.num_stored_classes)
    throw std::runtime_error(what + ": node stores " + std::to_string(s.size()) +
                             " classes but this map keeps K_s = " + std::to_string(model_.num_stored_classes));
  for (const ClassLogOdds& e : s)
    if (!palette().contains(e.class_id))
      throw std::runtime_error(what + ": class id " + std::to_string(e.class_id) + " is not in the palette");
  const bool rest_empty = s.size() == model_.num_classes;
  if (rest_empty != (s.others() == SemanticLogOdds::kEmpty))
    throw std::runtime_error(what + ": 'others' must be -inf exactly when every palette class is stored");
}

SemanticOcTreeNode* SemanticOcTree::setLeaf(const octomap::OcTreeKey& key, unsigned depth, SemanticLogOdds semantics,
                                            bool colour_set, Rgb colour) {
  if (depth > tree_depth) throw std::invalid_argument("SemanticOcTree::setLeaf: depth beyond the tree depth");
  bool just_created = ensureRoot();
  SemanticOcTreeNode* node = root;
  for (unsigned d = 0; d < depth; ++d) {
    const unsigned pos = octomap::computeChildIdx(key, tree_depth - 1 - d);
    bool created = false;
    if (!nodeChildExists(node, pos)) {
      if (!nodeHasChildren(node) && !just_created) {
        expandNode(node);  // a pruned leaf lies in the way
      } else {
        createNodeChild(node, pos)->setSemantics(prior_);
        created = true;
      }
    }
    node = getNodeChild(node, pos);
    just_created = created;
  }
  // Whatever lay below is replaced by the leaf.
  deleteDescendants(node);
  node->setSemantics(std::move(semantics));
  if (colour_set) node->setColour(colour);
  return node;
}

void SemanticOcTree::deleteDescendants(SemanticOcTreeNode* node) {
  // OctoMap frees a child array only in pruneNode() (deleteNodeChild() asserts that the
  // child it deletes has none): turn the 8 children into identical leaves, then prune.
  if (!nodeHasChildren(node)) return;
  for (unsigned i = 0; i < 8; ++i) {
    SemanticOcTreeNode* child = nodeChildExists(node, i) ? getNodeChild(node, i) : createNodeChild(node, i);
    deleteDescendants(child);
    child->setSemantics(prior_);
  }
  if (!pruneNode(node)) throw std::logic_error("SemanticOcTree: identical leaf children were not pruned");
}

void SemanticOcTree::assignLeaves(std::vector<LeafAssignment>& leaves) {
  uint64_t next_free = 0;
  for (const LeafAssignment& leaf : leaves) {
    if (leaf.depth > tree_depth) throw std::invalid_argument("SemanticOcTree::assignLeaves: depth beyond the tree depth");
    const uint64_t size = uint64_t(1) << (3 * (tree_depth - leaf.depth));
    if (leaf.morton & (size - 1)) throw std::invalid_argument("SemanticOcTree::assignLeaves: a leaf is not aligned to its depth");
    if (leaf.morton < next_free)
      throw std::invalid_argument("SemanticOcTree::assignLeaves: leaves are not sorted or overlap");
    next_free = leaf.morton + size;
    if (next_free > uint64_t(1) << (3 * tree_depth))
      throw std::invalid_argument("SemanticOcTree::assignLeaves: a leaf lies outside the key range");
  }
  clear();
  if (leaves.empty()) return;
  ensureRoot();
  assignRange(root, 0, leaves.data(), leaves.data() + leaves.size());
}

void SemanticOcTree::assignRange(SemanticOcTreeNode* node, unsigned depth, LeafAssignment* begin, LeafAssignment* end) {
  if (begin->depth == depth) {  // sorted and disjoint: the only leaf in this cube
    node->setSemantics(std::move(begin->semantics));
    return;
  }
  const unsigned shift = 3 * (tree_depth - 1 - depth);
  for (LeafAssignment* group = begin; group != end;) {
    const unsigned pos = (group->morton >> shift) & 7;
    LeafAssignment* group_end = group + 1;
    while (group_end != end && ((group_end->morton >> shift) & 7) == pos) ++group_end;
    assignRange(createNodeChild(node, pos), depth + 1, group, group_end);
    group = group_end;
  }
  if (!pruneNode(node)) fuseChildren(node);
}

std::ostream& SemanticOcTree::writeData(std::ostream& s) const {
  std::vector<uint8_t> block;
  ByteWriter w(block);
  w.u32(kParameterMagic);
  w.u16(kParameterVersion);
  w.u8(static_cast<uint8_t>(options_.num_stored_classes));
  const SemanticSensorModel& m = options_.sensor_model;
  w.f64(m.prob_hit);
  w.f64(m.prob_miss);
  w.f64(m.label_confidence);
  w.f32(m.clamp_min);
  w.f32(m.clamp_max);
  w.f64(m.prior_occupancy);
  w.u16(static_cast<uint16_t>(palette().size()));
  for (const SemanticClass& c : palette().classes()) {
    w.u16(c.id);
    w.u8(c.colour.r);
    w.u8(c.colour.g);
    w.u8(c.colour.b);
    w.string(c.name);
  }
  w.u8(root ? 1 : 0);
  std::vector<uint8_t> length;
  ByteWriter(length).u32(static_cast<uint32_t>(block.size()));
  s.write(reinterpret_cast<const char*>(length.data()), length.size());
  s.write(reinterpret_cast<const char*>(block.data()), block.size());
  return octomap::OccupancyOcTreeBase<SemanticOcTreeNode>::writeData(s);
}

std::istream& SemanticOcTree::readData(std::istream& s) {
  if (root != nullptr) throw std::runtime_error("SemanticOcTree .ot: reading into a tree that is not empty");
  uint8_t length_bytes[4];
  if (!s.read(reinterpret_cast<char*>(length_bytes), 4))
    throw std::runtime_error("SemanticOcTree .ot: parameter block missing");
  const uint32_t length = ByteReader(length_bytes, 4, "SemanticOcTree .ot").u32();
  if (length > (1u << 24)) throw std::runtime_error("SemanticOcTree .ot: parameter block of implausible size");
  std::vector<uint8_t> block(length);
  if (!s.read(reinterpret_cast<char*>(block.data()), length))
    throw std::runtime_error("SemanticOcTree .ot: parameter block truncated");
  ByteReader r(block.data(), block.size(), "SemanticOcTree .ot parameters");
  if (r.u32() != kParameterMagic) throw std::runtime_error("SemanticOcTree .ot: not a SemanticOcTree parameter block");
  const uint16_t version = r.u16();
  if (version != kParameterVersion)
    throw std::runtime_error("SemanticOcTree .ot: unsupported parameter version " + std::to_string(version));
  SemanticOcTreeOptions o;
  o.resolution = resolution;
  o.num_stored_classes = r.u8();
  o.sensor_model.prob_hit = r.f64();
  o.sensor_model.prob_miss = r.f64();
  o.sensor_model.label_confidence = r.f64();
  o.sensor_model.clamp_min = r.f32();
  o.sensor_model.clamp_max = r.f32();
  o.sensor_model.prior_occupancy = r.f64();
  std::vector<SemanticClass> classes(r.u16());
  for (SemanticClass& c : classes) {
    c.id = r.u16();
    c.colour.r = r.u8();
    c.colour.g = r.u8();
    c.colour.b = r.u8();
    c.name = r.string();
  }
  const bool has_root = r.u8() != 0;
  try {
    o.palette = ClassPalette(std::move(classes));
    setOptions(o);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("SemanticOcTree .ot: invalid parameters: ") + e.what());
  }
  if (!has_root) return s;
  root = new SemanticOcTreeNode();
  try {
    readNodesRecurs(s, root, 0);
  } catch (...) {
    clear();
    throw;
  }
  tree_size = calcNumNodes();
  size_changed = true;
  return s;
}

void SemanticOcTree::readNodesRecurs(std::istream& s, SemanticOcTreeNode* node, unsigned depth) {
  node->readData(s);
  validateSemantics(node->semantics(), "SemanticOcTree .ot node");
  char children_bits;
  if (!s.read(&children_bits, 1)) throw std::runtime_error("SemanticOcTree .ot: child mask truncated");
  const unsigned bits = static_cast<unsigned char>(children_bits);
  if (bits && depth == tree_depth) throw std::runtime_error("SemanticOcTree .ot: children below the maximum depth");
  for (unsigned i = 0; i < 8; ++i)
    if (bits & (1u << i)) readNodesRecurs(s, createNodeChild(node, i), depth + 1);
}

std::unique_ptr<SemanticOcTree> SemanticOcTree::read(std::istream& s) {
  std::string line;
  if (!std::getline(s, line) || line.compare(0, 9, "# Octomap") != 0)
    throw std::runtime_error("SemanticOcTree::read: not an OctoMap .ot stream (first line must start with '# Octomap')");
  std::string id;
  unsigned size = 0;
  double res = 0.0;
  if (!readHeader(s, id, size, res)) throw std::runtime_error("SemanticOcTree::read: malformed .ot header");
  if (id != "SemanticOcTree")
    throw std::runtime_error("SemanticOcTree::read: the file holds a '" + id + "', not a SemanticOcTree");
  if (!(res > 0.0) || !std::isfinite(res)) throw std::runtime_error("SemanticOcTree::read: invalid resolution");
  auto tree = std::make_unique<SemanticOcTree>(res);
  tree->readData(s);
  if (tree->size() != size)
    throw std::runtime_error("SemanticOcTree::read: header announces " + std::to_string(size) + " nodes, data holds " +
                             std::to_string(tree->size()));
  return tree;
}

std::unique_ptr<SemanticOcTree> SemanticOcTree::readFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("SemanticOcTree::readFile: cannot open '" + path + "'");
  return read(file);
}

}  // namespace roam
