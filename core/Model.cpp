#include "core/Model.hpp"

#include <algorithm>

#include "core/Comm.hpp"
#include "core/Error.hpp"

namespace shrike {

int Model::partId(const std::string& name) {
  for (size_t i = 0; i < partNames.size(); ++i)
    if (partNames[i] == name) return int(i);
  partNames.push_back(name);
  return int(partNames.size()) - 1;
}

void Model::claimBlock(const std::string& block, const Params& part) {
  for (const auto& [b, owner] : blockParts)
    if (b == block && owner != part.name())
      part.fail("block '" + block + "' is already the part '" + owner +
                "': each mesh block belongs to one part");
  blockParts.emplace_back(block, part.name());
}

int Model::meshBlock(const std::string& name, ElementType type, const Params& part) const {
  std::vector<std::string> names;
  for (size_t b = 0; b < mesh.blocks.size(); ++b) {
    const MeshBlock& blk = mesh.blocks[b];
    if (blk.name == name) {
      // An empty block has no element type to speak of (the file's may be "NULL").
      if (blk.numElements() == 0)
        part.fail("block '" + name + "' (id " + std::to_string(blk.id) +
                  ") is empty: it has no elements");
      if (blk.type != type)
        part.fail("block '" + name + "' has elements of type " + exodusName(blk.type) +
                  ", this part needs " + exodusName(type));
      return int(b);
    }
    names.push_back(blk.name);
  }
  std::string msg = "parameter 'Block' = '" + name + "' is not a block of the mesh";
  if (mesh.numNodes() == 0) msg += " (no mesh was given: set Mesh/File)";
  const std::string close = closestMatch(name, names);
  if (!close.empty()) msg += ". Did you mean '" + close + "'?";
  part.fail(msg + (names.empty() ? "" : ". Blocks: " + joinQuoted(names)));
}

int Model::particleSetBit(const std::string& name) const {
  for (size_t i = 0; i < particleSets.size(); ++i)
    if (particleSets[i] == name) return int(i);
  return -1;
}

}  // namespace shrike

namespace shrike {

int Model::nodeSetBit(const std::string& name) const {
  for (size_t i = 0; i < nodeSets.size(); ++i)
    if (nodeSets[i] == name) return int(i);
  return -1;
}

int Model::addNodeSet(const std::string& name) {
  const int bit = nodeSetBit(name);
  if (bit >= 0) return bit;
  if (nodeSets.size() >= 32)
    throw InputError("more than 32 FE node sets (parts and mesh node sets holding FE nodes): '" +
                     name + "' cannot be added");
  nodeSets.push_back(name);
  return int(nodeSets.size()) - 1;
}

}  // namespace shrike

namespace shrike {
void Model::sumAll(std::vector<double>& values) const {
  const ScopedTimer timed(reductions_);
  Comm::world().sumAll(values);
}
void Model::sumAll(std::vector<ExactSum>& values) const {
  const ScopedTimer timed(reductions_);
  Comm::world().sumAll(values);
}
void Model::addNodeLoads(const std::vector<double>& all, const Vec3View& target) const {
  const size_t n = all.size() / NodeLoads::kStride;
  if (n == 0) return;
  if (nodeIndexFor_ != nodes.count) {
    nodeIndex_.clear();
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.gid);
    for (int i = 0; i < nodes.count; ++i) nodeIndex_[gid(i)] = i;
    nodeIndexFor_ = nodes.count;
  }
  std::vector<size_t> order(n);
  for (size_t r = 0; r < n; ++r) order[r] = r;
  auto key = [&](size_t r) { return all[r * NodeLoads::kStride]; };
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return key(a) != key(b) ? key(a) < key(b) : a < b; });
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), target);
  for (size_t r : order) {
    const double* rec = all.data() + r * NodeLoads::kStride;
    const int count = int(rec[1]);
    const double* F = rec + 2 + 2 * NodeLoads::kMaxNodes;
    for (int j = 0; j < count; ++j) {
      const auto it = nodeIndex_.find(GlobalId(rec[2 + 2 * j]));
      if (it == nodeIndex_.end()) continue;  // a node this rank does not hold
      const double w = rec[3 + 2 * j];
      for (int d = 0; d < 3; ++d) f(it->second, d) += w * F[d];
    }
  }
  Kokkos::deep_copy(target, f);
}
std::vector<double> Model::allGather(const std::vector<double>& values) const {
  const ScopedTimer timed(reductions_);
  return Comm::world().allGather(values);
}
void Model::combine(Collective& c) const {
  const ScopedTimer timed(reductions_);
  c.combine();
}
void Model::maxAll(std::vector<double>& values) const {
  const ScopedTimer timed(reductions_);
  Comm::world().maxAll(values);
}
bool Model::rootRank() const {
  return Comm::world().root();
}
int Model::rank() const {
  return Comm::world().rank();
}
int Model::numRanks() const {
  return Comm::world().size();
}
}  // namespace shrike
