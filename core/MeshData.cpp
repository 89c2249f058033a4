#include "core/MeshData.hpp"

#include <algorithm>

namespace shrike {

const char* exodusName(ElementType t) {
  switch (t) {
    case ElementType::Hex8:
      return "HEX8";
    case ElementType::Shell4:
      return "SHELL4";
    case ElementType::Sphere:
      return "SPHERE";
  }
  return "?";
}

int nodesPerElement(ElementType t) {
  switch (t) {
    case ElementType::Hex8:
      return 8;
    case ElementType::Shell4:
      return 4;
    case ElementType::Sphere:
      return 1;
  }
  return 0;
}

int MeshData::numElements() const {
  int n = 0;
  for (const auto& b : blocks) n += b.numElements();
  return n;
}

const MeshBlock* MeshData::findBlock(const std::string& name) const {
  for (const auto& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

void MeshData::append(const MeshData& o) {
  const int nodeShift = numNodes();
  const int elemShift = numElements();
  long long maxNodeId = nodeIds.empty() ? numNodes() : 0, maxElemId = 0;
  for (auto id : nodeIds) maxNodeId = std::max(maxNodeId, id);
  if (nodeIds.empty())
    for (int i = 0; i < numNodes(); ++i) nodeIds.push_back(i + 1);
  for (const auto& b : blocks) {
    maxElemId = std::max(maxElemId, (long long)elemShift);
    for (auto id : b.elementIds) maxElemId = std::max(maxElemId, id);
  }
  int maxBlockId = 0, maxNsId = 0, maxSsId = 0;
  for (const auto& b : blocks) maxBlockId = std::max(maxBlockId, b.id);
  for (const auto& s : nodeSets) maxNsId = std::max(maxNsId, s.id);
  for (const auto& s : sideSets) maxSsId = std::max(maxSsId, s.id);

  x.insert(x.end(), o.x.begin(), o.x.end());
  y.insert(y.end(), o.y.begin(), o.y.end());
  z.insert(z.end(), o.z.begin(), o.z.end());
  for (int i = 0; i < o.numNodes(); ++i)
    nodeIds.push_back(maxNodeId + (o.nodeIds.empty() ? i + 1 : o.nodeIds[i]));
  const long long elemIdShift = maxElemId;
  int running = 0;  // element index inside `o`, for blocks that carry no id map
  for (auto b : o.blocks) {
    for (auto& c : b.connectivity) c += nodeShift;
    if (b.elementIds.empty())
      for (int e = 0; e < b.numElements(); ++e) b.elementIds.push_back(running + e + 1);
    for (auto& id : b.elementIds) id += elemIdShift;
    running += b.numElements();
    b.id += maxBlockId;
    blocks.push_back(std::move(b));
  }
  for (auto s : o.nodeSets) {
    for (auto& n : s.nodes) n += nodeShift;
    s.id += maxNsId;
    nodeSets.push_back(std::move(s));
  }
  for (auto s : o.sideSets) {
    for (auto& e : s.elements) e += elemShift;
    s.id += maxSsId;
    sideSets.push_back(std::move(s));
  }
}

}  // namespace shrike
