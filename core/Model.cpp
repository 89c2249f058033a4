#include "core/Model.hpp"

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
  const ScopedTimer t(reductions_);
  Comm::world().sumAll(values);
}
std::vector<double> Model::allGather(const std::vector<double>& values) const {
  const ScopedTimer t(reductions_);
  return Comm::world().allGather(values);
}
void Model::maxAll(std::vector<double>& values) const {
  const ScopedTimer t(reductions_);
  Comm::world().maxAll(values);
}
bool Model::rootRank() const { return Comm::world().root(); }
int Model::rank() const { return Comm::world().rank(); }
int Model::numRanks() const { return Comm::world().size(); }
}  // namespace shrike
