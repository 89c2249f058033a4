// The model: everything one run holds. Physics modules reach their own data through typed
// services (`model.service<MaterialLibrary>()`), so core/ knows the data layout it moves
// (particles, nodes) without knowing the physics that uses it.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "core/Collective.hpp"
#include "core/ExactSum.hpp"
#include "core/FeData.hpp"
#include "core/MeshData.hpp"
#include "core/Parameters.hpp"
#include "core/Particles.hpp"
#include "core/Timer.hpp"

namespace shrike {

class Scheduler;

// Quantities summed over all ranks for the time history (theory.md §7).
struct GlobalSums {
  double kinetic = 0, internal = 0, hourglass = 0, contact = 0, external = 0;
  std::array<double, 3> momentum{0, 0, 0};
  double mass = 0;
  long long particles = 0;
  // Extra named columns (wall forces, rigid-body resultants, ...), in registration order.
  std::vector<std::pair<std::string, double>> extra;
  double total() const { return kinetic + internal + hourglass + contact - external; }
};

// Records of loads on FE nodes (Model::addNodeLoads): record r adds w_j F_r to node j (a mesh
// node id) for up to kMaxNodes nodes; `key` orders the records (unique per source: a slave's
// global id).
struct NodeLoads {
  static constexpr int kMaxNodes = 5;
  static constexpr int kStride = 2 + 2 * kMaxNodes + 3;  // key, count, (node, w) pairs, F
  std::vector<double> data;
  void add(GlobalId key, int count, const GlobalId* node, const double* w, const double F[3]) {
    data.push_back(double(key)), data.push_back(double(count));
    for (int j = 0; j < kMaxNodes; ++j)
      data.push_back(j < count ? double(node[j]) : -1.0), data.push_back(j < count ? w[j] : 0.0);
    data.insert(data.end(), F, F + 3);
  }
};

// One rank's share of the GlobalSums, as exact sums (core/ExactSum.hpp): each item's term is
// added unrounded, so the totals over ranks are the same bits on any number of ranks
// (theory.md §6.4). Components add to it in Component::addSums.
struct LocalSums {
  ExactSum kinetic, internal, hourglass, contact, external;
  std::array<ExactSum, 3> momentum;
  ExactSum mass;
  long long particles = 0;
  std::vector<std::pair<std::string, ExactSum>> extra;  // registration order
  // The extra columns that are a largest value over the ranks instead of a sum: (index into
  // extra, this rank's value). Maxima are exact, so they too are the same on any rank count.
  std::vector<std::pair<size_t, double>> maxima;
  // A column another component already gave is added to (the hex8 and the shells' shares of
  // the eroded mass and energies): one column, exact sums, so the order does not matter.
  void column(const std::string& name, const ExactSum& v) {
    for (auto& [n, x] : extra)
      if (n == name) {
        x += v;
        return;
      }
    extra.emplace_back(name, v);
  }
  void column(const std::string& name, double v) { column(name, ExactSum(v)); }
  void maximum(const std::string& name, double v) {
    maxima.emplace_back(extra.size(), v);
    extra.emplace_back(name, ExactSum());
  }
  // The extra columns that are a ratio of two sums over the ranks (a mean over items whose
  // number changes): (index into extra, which holds the numerator; this rank's denominator).
  // The value is 0 where the denominator is.
  std::vector<std::pair<size_t, ExactSum>> ratios;
  void ratio(const std::string& name, const ExactSum& numerator, const ExactSum& denominator) {
    ratios.emplace_back(extra.size(), denominator);
    extra.emplace_back(name, numerator);
  }
};

struct TimeState {
  double time = 0;
  double dt = 0;        // dt^{n+1/2}: the step being taken
  double dtPrev = 0;    // dt^{n-1/2}: the previous step (0 before the first)
  double dtStable = 0;  // the stable step last computed, before any shortening to an end time
  long long step = 0;
};

struct Model {
  Params input;  // the validated input
  std::string inputFile;
  MeshData mesh;         // as read (on every rank; the decomposition picks what each rank owns)
  std::string meshFile;  // the path `mesh` was read from ("" without a mesh)
  ParticleSet particles;
  NodeData nodes;                          // FE nodes (filled by FE parts)
  std::vector<ElementBlockData> elements;  // FE element blocks
  std::vector<std::string> partNames;      // part id -> part name
  // SPH parts read from a SPHERE block of `mesh`: the block (index into mesh.blocks) and the
  // global id of its first element's particle (the others follow in the block's order). The
  // results keep the input's block, element and node ids through it.
  struct ParticleSource {
    int part = -1, meshBlock = -1;
    long long firstGid = 0;
  };
  std::vector<ParticleSource> particleSources;
  std::vector<std::string> particleSets;  // particle set bit -> name (from node sets)
  std::vector<std::string> nodeSets;      // FE node set bit -> name (mesh node sets, parts)
  TimeState t;
  Scheduler* scheduler = nullptr;
  // Set by the scheduler for the phases of a step in which particles were migrated and
  // re-sorted, so that neighbour lists must be rebuilt.
  bool rebuild = true;
  // Set with `rebuild` for the rebuild that follows a restart when an uninterrupted run would
  // not have rebuilt at that step: components refresh their search data (neighbour lists,
  // contact candidates) but keep their schedules and references, so the continued run does
  // what the uninterrupted one does.
  bool restartRebuild = false;
  // ... and the particles are where they were at the last rebuild (Scheduler::restarted): the
  // neighbour lists are rebuilt from the positions of that rebuild (ParticleSet xb, hb).
  bool restartExact = false;
  // The pre-load stage is running (core/Preload.hpp): only components with preload() run, the
  // particles and the nodes outside the relaxed parts stay where they are.
  bool preload = false;

  // The service of type T, created by `make` on first use.
  template <class T>
  T& service(const std::function<std::shared_ptr<T>()>& make) {
    auto& slot = services_[std::type_index(typeid(T))];
    if (!slot) slot = make();
    return *static_cast<T*>(slot.get());
  }
  template <class T>
  T* findService() const {
    auto it = services_.find(std::type_index(typeid(T)));
    return it == services_.end() ? nullptr : static_cast<T*>(it->second.get());
  }

  int partId(const std::string& name);  // adds the part when new
  // Marks mesh block `block` as the items of the part `part` (its list name); an InputError
  // naming both parts when another part has it already.
  void claimBlock(const std::string& block, const Params& part);
  // The index in `mesh.blocks` of the block `name` that the part `part` reads, which must hold
  // elements of `type`; an InputError naming the block, its id and the mesh's blocks otherwise
  // (unknown, empty, or of another element type).
  int meshBlock(const std::string& name, ElementType type, const Params& part) const;
  std::vector<std::pair<std::string, std::string>> blockParts;  // mesh block -> part
  // Global reductions for core (the pre-load's convergence measure). Modules never call them:
  // they declare what they need combined in a stage's Collective (tests/layering).
  void sumAll(std::vector<double>& values) const;
  void sumAll(std::vector<ExactSum>& values) const;  // exact: the same bits on any rank count
  void maxAll(std::vector<double>& values) const;
  // Loads on FE nodes that any rank may compute (contact reactions), added to `target` in one
  // order on every rank (theory.md §6.4): every rank's records (NodeLoads::data, gathered to
  // every rank by a stage's Collective) sorted by key, each rank adds w_j F to its nodes j, so
  // every copy of a node gets the same sum on any number of ranks.
  void addNodeLoads(const std::vector<double>& all, const Vec3View& target) const;
  std::vector<double> allGather(const std::vector<double>& values) const;  // rank order
  // What a component's stage declared, combined over the ranks (core/Collective.hpp): for the
  // scheduler, which runs every rank through the same stages.
  void combine(Collective& c) const;
  // Seconds spent in those reductions (waiting for other ranks included): the scheduler takes
  // them out of the phases' compute time that balancing by time measures.
  double reductionSeconds() const { return reductions_.seconds; }
  bool rootRank() const;
  int rank() const;  // this rank's index, 0 ... numRanks() - 1
  int numRanks() const;
  int particleSetBit(const std::string& name) const;  // -1 when absent
  int nodeSetBit(const std::string& name) const;      // -1 when absent
  int addNodeSet(const std::string& name);            // the bit of the set (added when new)

 private:
  std::map<std::type_index, std::shared_ptr<void>> services_;

 private:
  mutable Timer reductions_{"reductions"};
  mutable std::unordered_map<GlobalId, int> nodeIndex_;  // mesh node id -> index (addNodeLoads)
  mutable int nodeIndexFor_ = -1;                        // the node count it was built for
};

}  // namespace shrike
