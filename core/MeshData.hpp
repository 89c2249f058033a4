// A mesh as it is read from or written to Exodus II, on the host: the exchange format between
// the file, the mesh generators and the model builder. Indices are 0-based throughout; Exodus'
// 1-based numbering lives only inside core/io.
#pragma once

#include <string>
#include <vector>

namespace shrike {

enum class ElementType { Hex8, Shell4, Sphere };

// "HEX8", "SHELL4", "SPHERE": the Exodus names we write.
const char* exodusName(ElementType t);
int nodesPerElement(ElementType t);

struct MeshBlock {
  int id = 0;        // Exodus block id
  std::string name;  // block name (ex_put_name); "block_<id>" when the file has none
  ElementType type = ElementType::Hex8;
  std::vector<int> connectivity;  // numElements * nodesPerElement(type), 0-based node index
  std::vector<std::string> attributeNames;
  std::vector<double> attributes;     // numElements * attributeNames.size(), element-major
  std::vector<long long> elementIds;  // global element ids (Exodus element id map), 1-based values
  int numElements() const {
    return connectivity.empty() ? 0 : int(connectivity.size()) / nodesPerElement(type);
  }
};

struct NodeSetData {
  int id = 0;
  std::string name;
  std::vector<int> nodes;  // 0-based node indices
};

struct SideSetData {
  int id = 0;
  std::string name;
  std::vector<int> elements;  // 0-based index into the concatenation of all blocks' elements
  std::vector<int> sides;     // Exodus side numbers (1-based, per Exodus convention)
};

struct MeshData {
  std::string title = "shrike";
  std::vector<double> x, y, z;     // node coordinates
  std::vector<long long> nodeIds;  // global node ids (Exodus node id map), 1-based values
  std::vector<MeshBlock> blocks;
  std::vector<NodeSetData> nodeSets;
  std::vector<SideSetData> sideSets;

  int numNodes() const { return int(x.size()); }
  int numElements() const;
  const MeshBlock* findBlock(const std::string& name) const;
  // Appends `other` with its node and element numbering shifted after ours.
  void append(const MeshData& other);
};

}  // namespace shrike
