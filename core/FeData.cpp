#include "core/FeData.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace shrike {

void NodeData::resize(int n) {
  int fields = 0;
  forEachField([&](auto&) { ++fields; });
  constexpr int names = int(sizeof(kFieldNames) / sizeof(kFieldNames[0]));
  if (fields != names)
    throw std::logic_error("NodeData: forEachField has " + std::to_string(fields) +
                           " fields but kFieldNames " + std::to_string(names) + " names");
  int k = 0;
  forEachField([&](auto& view) {
    using V = std::decay_t<decltype(view)>;
    if (view.data() == nullptr)
      view = V(std::string("nodes.") + kFieldNames[k], n);
    else
      Kokkos::resize(view, n);
    ++k;
  });
}

void ElementBlockData::allocate(int n, int nodesPerElement, int points) {
  connectivity = Int2DView(name + ".connectivity", n, nodesPerElement);
  gid = GidView(name + ".gid", n);
  status = IntView(name + ".status", n);
  mass = ScalarView(name + ".mass", n);
  volume = ScalarView(name + ".volume", n);
  hourglassState = HourglassStateView(name + ".hourglass_state", n);
  step0 = ScalarView(name + ".step0", n);
  const int np = n * points;
  S = SymTensorView(name + ".S", np);
  D = SymTensorView(name + ".D", np);
  W = Vec3View(name + ".W", np);
  pointMaterial = IntView(name + ".material", np);
  pointStatus = IntView(name + ".point_status", np);
  p = ScalarView(name + ".p", np);
  c = ScalarView(name + ".c", np);
  rho = ScalarView(name + ".rho", np);
  e = ScalarView(name + ".e", np);
  epsp = ScalarView(name + ".epsp", np);
  q = ScalarView(name + ".q", np);
  damage = ScalarView(name + ".damage", np);
  temperature = ScalarView(name + ".temperature", np);
}

}  // namespace shrike
