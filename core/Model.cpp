#include "core/Model.hpp"

namespace shrike {

int Model::partId(const std::string& name) {
  for (size_t i = 0; i < partNames.size(); ++i)
    if (partNames[i] == name) return int(i);
  partNames.push_back(name);
  return int(partNames.size()) - 1;
}

int Model::particleSetBit(const std::string& name) const {
  for (size_t i = 0; i < particleSets.size(); ++i)
    if (particleSets[i] == name) return int(i);
  return -1;
}

}  // namespace shrike
