// Contact type "Nodes to Surface" (theory.md §5.4): penalty node-to-face contact between FE
// parts. The slaves are the nodes of the exterior faces of the slave parts (and of the slave
// side sets' faces, and the slave node sets' nodes), the masters the exterior faces of the
// master parts and the master side sets' faces (hex8 solids, two-sided shells with their
// thickness, rigid bodies); each slave node is treated by the rank owning one of its elements;
// optionally the other way round too (Symmetric, two passes) and a part's nodes against
// its own faces (Self Contact). The penalty force on a slave node goes, with the opposite sign,
// to the face's nodes by the shape functions at the projection point, so the momentum of the
// system is conserved exactly; rigid faces pass it to their body through the node forces.
// The face set, projection, stiffness, friction, search and diagnostics are ContactCommon's.
#include <Kokkos_ScatterView.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/io/Checkpoint.hpp"
#include "modules/contact/ContactCommon.hpp"

namespace shrike {

namespace {

using namespace contact;

class NodeSurfaceContact : public ContactInterface {
 public:
  static Spec spec() {
    Spec s;
    s.strings("Slave Parts", {},
              "FE parts whose exterior-face nodes are the slaves (shells: every node); this, "
              "'Slave Side Sets' or 'Slave Node Sets' is required");
    s.strings("Slave Side Sets", {},
              "Exodus side sets (names or ids) whose faces' nodes are slaves too; their faces "
              "are the slave faces of 'Symmetric' and 'Self Contact' (exterior faces of Solid or "
              "Shell parts' blocks)");
    s.strings("Slave Node Sets", {},
              "Exodus node sets (names or ids) whose nodes are slaves too (nodes of exterior "
              "faces of Solid or Shell parts' blocks)");
    s.strings("Master Parts", {},
              "FE parts whose exterior faces are the masters (solids, two-sided shells, rigid "
              "bodies); may be empty with 'Self Contact'");
    s.strings("Master Side Sets", {},
              "Exodus side sets (names or ids) whose faces are masters too, e.g. to restrict the "
              "contact to part of a boundary (LS-DYNA *SET_SEGMENT): exterior faces of Solid or "
              "Shell parts' blocks, oriented outward as the parts' faces");
    s.boolean("Symmetric", false,
              "two passes: the master faces' nodes are slaves against the slave faces (of "
              "'Slave Parts' and 'Slave Side Sets') too");
    s.boolean("Self Contact", false,
              "the slave faces (of 'Slave Parts' and 'Slave Side Sets') are masters for the "
              "slave nodes too; a node never "
              "contacts a face it belongs to nor a face sharing a node with one of those");
    addPenaltySpec(s,
                   "s of the soft-constraint stiffness s m / dt^2, m the reduced mass of the slave "
                   "node and the "
                   "face point (the node's mass on a rigid face) "
                   "(LS-DYNA SOFT = 1, SOFSCL); the only term for rigid masters");
    s.string("Slave Nodes", "Exterior",
             "'Exterior': the nodes of the slave parts' exterior faces; 'All': every node of the "
             "slave parts' deformable blocks (an eroding part, e.g. a Lagrangian bird, exposes its "
             "inner nodes: "
             "LS-DYNA's ERODING_NODES_TO_SURFACE)")
        .oneOf({"Exterior", "All"});
    s.boolean("Eroding", false,
              "eroding contact (LS-DYNA *CONTACT_ERODING_NODES_TO_SURFACE): the master surface "
              "of eroding parts follows the erosion as in 'Particles to Surface' (with "
              "'Symmetric' or 'Self Contact' the slave parts' surface too), every node of the "
              "slave parts' solids is a slave (erosion exposes the inner ones) and a slave node "
              "that belongs to no live element any more leaves the contact (theory.md §5.5); "
              "parts only (no side sets)");
    s.string("Initial Penetration", "Report",
             "what to do with nodes inside a master at t = 0: 'Report' (count and largest "
             "depth printed; the penalty pushes them out) or 'Error' (stop before the run)")
        .oneOf({"Report", "Error"});
    return s;
  }

  explicit NodeSurfaceContact(const Params& p)
      : p_(p),
        name_(p.name()),
        opt_(penaltyOptions(p)),
        symmetric_(p.boolean("Symmetric")),
        self_(p.boolean("Self Contact")),
        eroding_(p.boolean("Eroding")) {
    if (p.strings("Slave Parts").empty() && p.strings("Slave Side Sets").empty() &&
        p.strings("Slave Node Sets").empty())
      p.fail(
          "'Slave Parts' must name at least one FE part (or 'Slave Side Sets' a side set, "
          "'Slave Node Sets' a node set)");
    if (p.strings("Master Parts").empty() && p.strings("Master Side Sets").empty() && !self_)
      p.fail(
          "'Master Parts' must name at least one FE part (or 'Master Side Sets' a side set, "
          "or set 'Self Contact' to true)");
    for (const char* sets : {"Master Side Sets", "Slave Side Sets"})
      if (eroding_ && !p.strings(sets).empty())
        p.fail(std::string("'Eroding' needs the surfaces as parts: the faces of '") + sets +
               "' cannot follow the erosion (name the parts in 'Master Parts' / 'Slave Parts', "
               "or set 'Eroding' to false)");
  }

  // theory.md §5.5: every node of the eroding parts' blocks is held by every rank; with
  // `Slave Nodes` = All, every node of the slave parts' blocks (the slave list is the same on
  // every rank: 3 ranks split the Lagrangian bird, and the ranks' lists of its nodes differed).
  void prepare(Model& model) override {
    if (eroding_) ErodingSurface::prepare(model, interfaceParts(model));
    if (p_.string("Slave Nodes") == "All")
      ErodingSurface::prepare(model, partsOf(model, {"Slave Parts"}));
  }

  std::string name() const override { return "contact " + name_; }
  std::vector<Phase> phases() const override { return {Phase::Contact}; }

  // Two stages: the interface, with this rank's claim on each slave (core/Collective.hpp); then
  // the rank that treats each slave, the lowest claimant over the ranks.
  bool setupStage(int stage, Model& model, Collective& c) override {
    if (stage == 0) {
      c.max(setupInterface(model));
      return true;
    }
    const int me = model.rank(), P = model.numRanks();
    const std::vector<double>& r = c.maxima();
    treated_.assign(r.size(), 0);
    for (size_t k = 0; k < r.size(); ++k) {
      int owner = int(-r[k]);
      if (owner >= P) owner = 0;  // (no element holds it: cannot happen for a face's node)
      treated_[k] = owner == me;
    }
    return false;
  }

  // The slaves, the masters and their faces; returns this rank's claim on each slave for the
  // rank that treats it (theory.md §5.4): the lowest rank owning an element of the node in the
  // element decomposition (RCB), so the slaves are shared out as the elements are; a rigid
  // body's node (every rank holds the whole body) by its index. Minus the rank, so that the
  // maximum over the ranks is the lowest claimant.
  std::vector<double> setupInterface(Model& model) {
    const size_t np = model.partNames.size();
    std::vector<char> isSlave(np, 0), isMaster(np, 0);
    std::vector<int> slaves, masters;
    for (const auto& n : p_.strings("Slave Parts")) {
      const int k = partIndex(model, n, p_, "Slave Parts");
      if (!isSlave[size_t(k)]) slaves.push_back(k);
      isSlave[size_t(k)] = 1;
    }
    for (const auto& n : p_.strings("Master Parts")) {
      const int k = partIndex(model, n, p_, "Master Parts");
      if (isSlave[size_t(k)])
        p_.fail("part '" + n +
                "' is in both 'Slave Parts' and 'Master Parts': contact of a part "
                "with itself is 'Self Contact' = true");
      if (!isMaster[size_t(k)]) masters.push_back(k);
      isMaster[size_t(k)] = 1;
    }
    // The slave faces (the slave parts' and side sets') and the master faces; the slave
    // faces are masters too with Self Contact (their own nodes) or Symmetric (the master
    // parts' nodes).
    std::vector<FaceRef> slaveFaces = partFaces(model, slaves, p_, "Slave Parts");
    {
      const auto ss = sideSetFaces(model, p_.strings("Slave Side Sets"), p_, "Slave Side Sets");
      slaveFaces.insert(slaveFaces.end(), ss.begin(), ss.end());
      std::sort(slaveFaces.begin(), slaveFaces.end());
      slaveFaces.erase(std::unique(slaveFaces.begin(), slaveFaces.end()), slaveFaces.end());
    }
    const std::vector<FaceRef> masterRefs = masterFaces(model, p_, masters);
    {
      std::vector<FaceRef> both;
      std::set_intersection(slaveFaces.begin(), slaveFaces.end(), masterRefs.begin(),
                            masterRefs.end(), std::back_inserter(both));
      if (!both.empty())
        p_.fail(std::to_string(both.size()) +
                " face(s) are both slave faces ('Slave Parts', "
                "'Slave Side Sets') and master faces ('Master Parts', 'Master Side Sets'): "
                "contact of a surface with itself is 'Self Contact' = true");
    }
    if ((self_ || symmetric_) && slaveFaces.empty())
      p_.fail(std::string("'") + (self_ ? "Self Contact" : "Symmetric") +
              "' needs slave faces: 'Slave Parts' or 'Slave Side Sets' (a node set has none)");
    std::vector<FaceRef> faceRefs = masterRefs;
    if (self_ || symmetric_) {
      faceRefs.insert(faceRefs.end(), slaveFaces.begin(), slaveFaces.end());
      std::sort(faceRefs.begin(), faceRefs.end());
    }
    if (eroding_) {
      // theory.md §5.5: the eroding surface of the master parts (and of the slave parts when
      // their faces are masters too); the erosion of every part of the interface is followed.
      std::vector<int> surface = masters;
      if (self_ || symmetric_) surface.insert(surface.end(), slaves.begin(), slaves.end());
      std::sort(surface.begin(), surface.end());
      erosion_.setup(model, interfaceParts(model), surface);
      isSlavePart_ = isSlave;
      F_ = erosion_.faces(model);
    } else {
      F_ = makeFaceSet(model, faceRefs);
    }
    FaceSet own = makeFaceSet(model, slaveFaces);
    FaceSet other = symmetric_ ? makeFaceSet(model, masterRefs) : FaceSet{};
    // The slave nodes: every node of a slave face (pass 1) and of the slave node sets (pass 1)
    // and, when symmetric, of a master face (pass 2); their contact thickness is the largest
    // half-thickness of their shells (0 on solids).
    std::map<int, int> slot;  // node -> slave index
    std::vector<int> node;
    std::vector<double> radius;
    std::vector<char> pass1, pass2;
    auto addNode = [&](int i, double half, bool first) {
      auto [it, fresh] = slot.emplace(i, int(node.size()));
      if (fresh) node.push_back(i), radius.push_back(0), pass1.push_back(0), pass2.push_back(0);
      const size_t s = size_t(it->second);
      radius[s] = std::max(radius[s], half);
      (first ? pass1 : pass2)[s] = 1;
    };
    auto addNodes = [&](const FaceSet& S, bool first) {
      auto fn = Kokkos::create_mirror_view_and_copy(HostSpace(), S.nodes);
      auto fh = Kokkos::create_mirror_view_and_copy(HostSpace(), S.halfThickness);
      for (int f = 0; f < S.count; ++f)
        for (int a = 0; a < 4; ++a) addNode(fn(f, a), fh(f), first);
    };
    addNodes(own, true);
    {
      const std::vector<int> setNodes =
          nodeSetNodes(model, p_.strings("Slave Node Sets"), p_, "Slave Node Sets");
      if (!setNodes.empty()) {
        // Their thickness: the largest half-thickness of the shells they are on.
        std::vector<double> half(size_t(model.nodes.count), 0.0);
        for (const auto& E : model.elements) {
          if (E.type != ElementType::Shell4) continue;
          auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces);
          for (size_t k = 0; k < f.extent(0); ++k)
            for (int a = 0; a < 4; ++a)
              half[size_t(f(k, a))] = std::max(half[size_t(f(k, a))], 0.5 * E.thickness);
        }
        for (int i : setNodes) addNode(i, half[size_t(i)], true);
      }
    }
    // Every node of a deformable block, inner ones too (erosion exposes them), in the block's
    // face order: the same list on every rank (each holds them all, prepare()).
    auto addBlockNodes = [&](const ElementBlockData& E, bool first) {
      for (const auto& f : E.allFaces)
        for (int a = 0; a < 4; ++a) addNode(f[size_t(a)], 0.0, first);
    };
    if (p_.string("Slave Nodes") == "All")  // a rigid body's inner nodes are never exposed
      for (const auto& E : model.elements)
        if (E.body < 0 && isSlave[size_t(E.part)]) addBlockNodes(E, true);
    if (symmetric_) addNodes(other, false);
    if (eroding_)
      for (const auto& E : model.elements) {
        if (E.body >= 0) continue;
        const bool slave = isSlave[size_t(E.part)], master = isMaster[size_t(E.part)];
        if (slave || (master && symmetric_)) addBlockNodes(E, slave);
      }
    numSlaves_ = int(node.size());
    // The neighbourhood a node must not contact (theory.md §5.4): the nodes of the faces it
    // belongs to; a face with one of them is excluded. Every face of the model's exterior
    // that the node is on counts, whether or not it is a master of this interface.
    std::vector<std::vector<int>> facesOfNode(size_t(model.nodes.count));
    std::vector<std::array<int, 4>> allFaces;
    for (const auto& E : model.elements) {
      // An eroding part's faces: all of them, inner ones too (they may become exterior).
      const bool inner =
          eroding_ && E.body < 0 && (isSlave[size_t(E.part)] || isMaster[size_t(E.part)]);
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces);
      auto addFace = [&](const std::array<int, 4>& q) {
        allFaces.push_back(q);
        for (int a = 0; a < 4; ++a)
          facesOfNode[size_t(q[size_t(a)])].push_back(int(allFaces.size()) - 1);
      };
      if (inner)
        for (const auto& q : E.allFaces) addFace(q);
      else
        for (size_t k = 0; k < f.extent(0); ++k) addFace({f(k, 0), f(k, 1), f(k, 2), f(k, 3)});
    }
    ring_.assign(node.size(), {});
    for (size_t s = 0; s < node.size(); ++s) {
      auto& r = ring_[s];
      r.push_back(node[s]);
      for (int g : facesOfNode[size_t(node[s])])
        for (int b : allFaces[size_t(g)]) r.push_back(b);
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
    }
    // Which faces each slave may touch: pass 1 the master faces (and with Self Contact the
    // slave faces), pass 2 the slave faces.
    faceIsSlave_.assign(size_t(F_.count), 0);
    if (!eroding_)
      for (int f = 0; f < F_.count; ++f)
        faceIsSlave_[size_t(f)] =
            std::binary_search(slaveFaces.begin(), slaveFaces.end(), faceRefs[size_t(f)]);
    pass1_ = pass1, pass2_ = pass2;
    // The interface force is the force on the master parts: the reactions on their faces and,
    // in the second pass, the forces on their nodes (with no master parts: on the faces).
    selfOnly_ = masterRefs.empty();
    slaveMaster_ = IntView("contact.slave_master", node.size());
    auto hsm = Kokkos::create_mirror_view(slaveMaster_);
    for (size_t k = 0; k < node.size(); ++k) hsm(k) = pass2[k];
    Kokkos::deep_copy(slaveMaster_, hsm);
    surfaceChanged(model);
    slaveNode_ = IntView("contact.slave_nodes", node.size());
    slaveRadius_ = ScalarView("contact.slave_radius", node.size());
    auto hn = Kokkos::create_mirror_view(slaveNode_);
    auto hr = Kokkos::create_mirror_view(slaveRadius_);
    for (size_t s = 0; s < node.size(); ++s) hn(s) = node[s], hr(s) = radius[s];
    Kokkos::deep_copy(slaveNode_, hn), Kokkos::deep_copy(slaveRadius_, hr);
    slaveLive_ = IntView("contact.slave_live", node.size());
    Kokkos::deep_copy(slaveLive_, 1);
    if (eroding_) updateLiveSlaves(model);
    const int me = model.rank(), P = model.numRanks();
    std::vector<char> used(size_t(model.nodes.count), 0);
    for (const auto& E : model.elements) {
      if (E.body >= 0) continue;
      auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
      for (size_t e = 0; e < c.extent(0); ++e)
        for (size_t a = 0; a < c.extent(1); ++a) used[size_t(c(e, a))] = 1;
    }
    auto body = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.body);
    std::vector<double> r(node.size());
    for (size_t k = 0; k < node.size(); ++k)
      r[k] = body(node[k]) >= 0 ? -double(int(k) % P)
                                : (used[size_t(node[k])] ? -double(me) : -double(P));
    return r;
  }

  // The contact phase in stages (ContactStages).
  bool runStage(Phase, int stage, Model& model, Collective& c) override {
    return stages_.run(*this, stage, model, c);
  }

  // theory.md §5.5: the surface and the slaves follow the elements eroded on any rank; the last
  // step's forces complete their work on the faces they acted on first (eq. (56)).
  void onErosion(Model& model) {
    settleWork(model);
    rebuildSurface(model);
  }

  // The step's totals over the ranks (computeForces): the reactions into the nodes' contact
  // forces and the diagnostics.
  void applyTotals(Model& model, const Collective& c) {
    model.addNodeLoads(c.records(), model.nodes.fc);
    diag_.apply(c.sums(), c.maxima(), stages_.first);
    if (stages_.first) diag_.reportInitial(model, p_, name_, "node(s)");
  }

  void addSums(const Model& model, LocalSums& s) const override { diag_.addSums(model, s, name_); }
  // Restart: the energy integral (this rank's share) and the last values, the search schedule
  // and the stiffness step, and the per-slave history of the energy integral: the last step's
  // force on each slave node, its face (an index into the face set, which every rank gathers
  // from the whole mesh in the same order whatever the number of ranks) and the shape
  // functions at the projection point. The history is keyed by the slave node's mesh id and
  // written by the rank whose copy is counted (the one that treats the slave), so on another
  // number of ranks it goes to the rank that treats the node there.
  void saveState(StateWriter& w, const Model& model) const override {
    diag_.save(w);
    if (eroding_) w.values("eroded", erosion_.save());
    w.values("schedule", {double(stepsSinceSearch_), stiffnessDt_, double(F_.count)});
    std::vector<long long> keys;
    std::vector<double> rows;
    historyRows(model, keys, &rows);
    w.items("slaves", "history", keys, rows, kHistory);
  }
  void loadState(const StateReader& r, Model& model) override {
    diag_.load(r);
    if (eroding_) {
      erosion_.load(model, r.values("eroded"));
      rebuildSurface(model);
    }
    const auto s = r.values("schedule");
    if (s.size() != 3) r.fail("contact '" + name_ + "': malformed state");
    if (long(s[2]) != F_.count)
      r.fail("contact '" + name_ + "': the checkpoint has " + std::to_string(long(s[2])) +
             " master faces, this model " + std::to_string(F_.count) + ": it is of another model");
    stepsSinceSearch_ = int(s[0]), stiffnessDt_ = s[1];
    std::vector<long long> keys;
    historyRows(model, keys, nullptr);
    const long long total = r.totalOverRanks((long long)keys.size());
    if (r.count("slaves") != total)
      r.fail("contact '" + name_ + "': the checkpoint has " + std::to_string(r.count("slaves")) +
             " slave nodes, this model " + std::to_string(total) + ": it is of another model");
    const std::vector<double> rows = r.items("slaves", "history", keys, kHistory);
    allocateHistory();
    auto hf = Kokkos::create_mirror_view(prevFace_);
    auto hN = Kokkos::create_mirror_view(prevN_);
    auto hF = Kokkos::create_mirror_view(prevF_);
    auto hg = Kokkos::create_mirror_view(lastGap_);
    auto ho = Kokkos::create_mirror_view(offset_);
    Kokkos::deep_copy(hf, -1);
    Kokkos::deep_copy(hN, 0.0), Kokkos::deep_copy(hF, 0.0);
    Kokkos::deep_copy(hg, 0.0), Kokkos::deep_copy(ho, 0.0);
    for (size_t k = 0; k < keys.size(); ++k) {
      const double* row = rows.data() + k * kHistory;
      const int slave = countedSlaves_[k];
      const double f = row[0];
      if (!(f >= -1 && f < F_.count) || f != std::floor(f))
        r.fail("contact '" + name_ + "': slave node " + std::to_string(keys[k]) +
               " has no valid face (" + std::to_string(f) + ")");
      hf(slave) = int(f);
      for (int q = 0; q < 4; ++q) hN(slave, q) = row[1 + q];
      for (int d = 0; d < 3; ++d) hF(slave, d) = row[5 + d];
      hg(slave) = row[8], ho(slave) = row[9];
    }
    Kokkos::deep_copy(prevFace_, hf), Kokkos::deep_copy(prevN_, hN), Kokkos::deep_copy(prevF_, hF);
    Kokkos::deep_copy(lastGap_, hg), Kokkos::deep_copy(offset_, ho);
    initialised_ = true;  // no initial-penetration report, no reset of the energy
  }

  // theory.md eq. (56) before the surface changes: the last step's force on each slave does
  // its work over the step just ended on the face it acted on (its index is that of the old
  // face set); the sum waits in pendingWork_ for this step's energy update. (Public: a Kokkos
  // kernel cannot be in a private member function.)
  void settleWork(Model& model) {
    const int n = numSlaves_;
    if (int(prevFace_.extent(0)) != n) return;
    auto sn = slaveNode_;
    auto pface = prevFace_;
    auto pN = prevN_;
    auto pF = prevF_;
    auto nv = model.nodes.v;
    const FaceSet F = F_;
    const double halfDt = 0.5 * model.t.dtPrev;
    ExactSum w;
    Kokkos::parallel_reduce(
        "shrike::contact_nodes_settle_work", RangePolicy(0, n),
        KOKKOS_LAMBDA(int s, ExactSum& q) {
          if (pface(s) < 0) return;
          const int i = sn(s);
          const double vh[3] = {nv(i, 0), nv(i, 1), nv(i, 2)};
          const double Np[4] = {pN(s, 0), pN(s, 1), pN(s, 2), pN(s, 3)};
          double vrel[3];
          relativeVelocity(vh, nv, F, pface(s), Np, vrel);
          q += -(halfDt * (pF(s, 0) * vrel[0] + pF(s, 1) * vrel[1] + pF(s, 2) * vrel[2]));
          pface(s) = -1;
        },
        ExactReducer<ExactSum>(w));
    pendingWork_ += w;
  }

 private:
  // face, 4 shape functions, 3 force components, the gap and offset of eq. (52b)
  static constexpr int kHistory = 10;

  // The slaves this rank treats (treated_), by slave index into countedSlaves_, with their
  // nodes' mesh ids; with `rows`, their history rows.
  void historyRows(const Model& model, std::vector<long long>& keys,
                   std::vector<double>* rows) const {
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
    auto sn = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveNode_);
    const bool have = int(prevFace_.extent(0)) == numSlaves_;
    auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), prevFace_);
    auto hN = Kokkos::create_mirror_view_and_copy(HostSpace(), prevN_);
    auto hF = Kokkos::create_mirror_view_and_copy(HostSpace(), prevF_);
    auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), lastGap_);
    auto ho = Kokkos::create_mirror_view_and_copy(HostSpace(), offset_);
    countedSlaves_.clear();
    keys.clear();
    if (rows) rows->clear();
    for (int s = 0; s < numSlaves_; ++s) {
      const int i = sn(s);
      if (!treated_[size_t(s)]) continue;
      countedSlaves_.push_back(s);
      keys.push_back((long long)gid(i));
      if (!rows) continue;
      rows->push_back(have ? double(hf(s)) : -1.0);
      for (int q = 0; q < 4; ++q) rows->push_back(have ? hN(s, q) : 0.0);
      for (int d = 0; d < 3; ++d) rows->push_back(have ? hF(s, d) : 0.0);
      rows->push_back(have ? hg(s) : 0.0), rows->push_back(have ? ho(s) : 0.0);
    }
  }

  void allocateHistory() {
    prevFace_ = IntView("contact.prev_face", size_t(numSlaves_));
    prevN_ = Kokkos::View<double* [4], Layout, MemSpace>("contact.prev_shape", size_t(numSlaves_));
    prevF_ = Vec3View("contact.prev_force", size_t(numSlaves_));
    lastGap_ = ScalarView("contact.last_gap", size_t(numSlaves_));
    offset_ = ScalarView("contact.offset", size_t(numSlaves_));
    Kokkos::deep_copy(prevFace_, -1);
  }

  // The parts of the interface, slaves and masters (the eroding contact follows them all).
  std::vector<int> interfaceParts(const Model& model) const {
    return partsOf(model, {"Slave Parts", "Master Parts"});
  }
  // The parts named in the parameters `keys`, sorted, each once.
  std::vector<int> partsOf(const Model& model, std::initializer_list<const char*> keys) const {
    std::vector<int> parts;
    for (const char* key : keys)
      for (const auto& n : p_.strings(key)) parts.push_back(partIndex(model, n, p_, key));
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
  }

  // After the face set changed: which faces are slave faces and master parts' faces, their
  // nodes (exclusion rule) and the largest depth a solid face takes penetrations to, half its
  // element's V / A (§5.2).
  void surfaceChanged(Model& model) {
    auto fp = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.part);
    if (eroding_) {
      faceIsSlave_.assign(size_t(F_.count), 0);
      for (int f = 0; f < F_.count; ++f) faceIsSlave_[size_t(f)] = isSlavePart_[size_t(fp(f))];
    }
    faceMaster_ = IntView("contact.face_master", size_t(F_.count));
    auto hfm = Kokkos::create_mirror_view(faceMaster_);
    for (int f = 0; f < F_.count; ++f) hfm(f) = selfOnly_ || !faceIsSlave_[size_t(f)];
    Kokkos::deep_copy(faceMaster_, hfm);
    faceNodes_ = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.nodes);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    auto fv = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.volume);
    auto ft = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.twoSided);
    depth_ = 0;
    for (int f = 0; f < F_.count; ++f) {
      if (ft(f)) continue;
      double X[4][3], cr[3];
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d) X[a][d] = x(faceNodes_(f, a), d);
      faceCross(X, cr);
      const double A = 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
      if (A > 0) depth_ = std::max(depth_, 0.5 * fv(f) / A);
    }
  }

  // theory.md §5.5: the surface for the eroded set known now, and the slaves still live.
  void rebuildSurface(Model& model) {
    F_ = erosion_.faces(model);
    surfaceChanged(model);
    updateLiveSlaves(model);
  }

  // theory.md eq. (75): a slave node that belongs to no live element leaves the contact.
  void updateLiveSlaves(Model& model) {
    const std::vector<char> live = erosion_.liveNodes(model);
    auto sn = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveNode_);
    auto h = Kokkos::create_mirror_view(slaveLive_);
    for (int s = 0; s < numSlaves_; ++s) {
      h(s) = live[size_t(sn(s))];
    }
    Kokkos::deep_copy(slaveLive_, h);
  }

  // Face f is a candidate for slave s: the right pass, and not in the slave's neighbourhood.
  bool allowed(int s, int f) const {
    const bool slaveFace = faceIsSlave_[size_t(f)];
    const bool pass =
        (pass1_[size_t(s)] && (!slaveFace || self_)) || (pass2_[size_t(s)] && slaveFace);
    if (!pass) return false;
    const auto& r = ring_[size_t(s)];
    for (int a = 0; a < 4; ++a)
      if (std::binary_search(r.begin(), r.end(), faceNodes_(f, a))) return false;
    return true;
  }

  // The search margin's speeds: this rank's fastest slave node with mass and the face nodes'
  // largest speed; their maxima over the ranks (a Collective) go to search().
  std::vector<double> searchSpeeds(const Model& model) const {
    const auto& N = model.nodes;
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
    auto sn = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveNode_);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
    double vmax = 0;
    for (int s = 0; s < numSlaves_; ++s) {
      const int i = sn(s);
      if (m(i) > 0)
        vmax = std::max(vmax, std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2)));
    }
    return {vmax, largestFaceNodeSpeed(F_, N.v)};
  }

  // theory.md §5.3 with the slave nodes as the points. Each slave node is treated by one rank
  // only, treated_ (the nodes of exterior faces are held by every rank). `g`: the maxima over
  // the ranks of searchSpeeds().
  // stages_.keepSchedule (the extra search after a restart): new candidates, but the schedule and
  // the stiffness step stay those of the uninterrupted run.
  void search(Model& model, const std::vector<double>& g) {
    const bool keepSchedule = stages_.keepSchedule;
    if (!keepSchedule) stepsSinceSearch_ = 0;
    const auto& N = model.nodes;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
    auto sn = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveNode_);
    auto sr = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveRadius_);
    auto hl = Kokkos::create_mirror_view_and_copy(HostSpace(), slaveLive_);
    auto fh = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.halfThickness);
    const int n = numSlaves_;
    double rmax = 0, hmax = 0;
    std::vector<double> pts(3 * size_t(n));
    std::vector<char> active(static_cast<size_t>(n));
    // Massless nodes (their elements turned into particles) take no force (computeForces).
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
    for (int s = 0; s < n; ++s) {
      const int i = sn(s);
      rmax = std::max(rmax, sr(s));
      for (int d = 0; d < 3; ++d) pts[3 * size_t(s) + size_t(d)] = x(i, d);
      active[size_t(s)] = treated_[size_t(s)] && hl(s) && m(i) > 0;
    }
    for (int k = 0; k < F_.count; ++k) hmax = std::max(hmax, fh(k));
    // The stable step, not the step just taken: the last step of a run, shortened to land on
    // the end time, must not make the soft stiffness s m / dt^2 of the next steps (and of the
    // final history row) larger.
    const double dt = model.t.dtStable > 0 ? model.t.dtStable : (model.t.dt > 0 ? model.t.dt : 0.0);
    // The soft stiffness's step: the largest so far (theory.md §5.4): a spring that stiffens
    // while a node is loaded puts 1/2 dk g^2 into the model when the step falls.
    if (dt > 0 && !keepSchedule) stiffnessDt_ = std::max(stiffnessDt_, dt);
    // The relative motion over the search interval (2x allowance for a growing step), and the
    // depth to which a solid face takes penetrations (a node at rest inside a face's element
    // must stay listed: nodes have no thickness of their own to cover it).
    const double margin = 2 * rmax + hmax + depth_ + 2.0 * (g[0] + g[1]) * dt * opt_.interval;
    bucketCandidates(
        F_, N.x, pts, active, margin, [this](int s, int f) { return allowed(s, f); }, candStart_,
        candFace_);
  }

 public:  // the functions that hold kernels: CUDA takes no device lambda in a private member
  // theory.md eqs. (50)-(53), (55), (56): gap, penalty force on the slave node, its reaction on the
  // face nodes, friction, diagnostics. Declares in `c` this rank's load records and totals.
  void computeForces(Model& model, bool first, Collective& c) {
    auto& N = model.nodes;
    const int n = numSlaves_;
    auto nx = N.x;
    auto nvs = N.vs;
    auto m = N.m;
    const FaceSet F = F_;
    auto cs = candStart_;
    auto cf = candFace_;
    auto sn = slaveNode_;
    auto sr = slaveRadius_;
    auto live = slaveLive_;
    auto fmas = faceMaster_;
    auto smas = slaveMaster_;
    const double dt = model.t.dt > 0 ? model.t.dt : 0.0;
    const PenaltyOptions opt = opt_;
    // The soft stiffness with the step of the last search (a step shortened to land on an
    // output time must not stiffen the contact).
    const double dtk = stiffnessDt_ > 0 ? stiffnessDt_ : dt;
    // Force on the masters (3) and the energy's change (minus the work, eq. (56)): exact sums
    // of the slaves' terms (theory.md §6.4).
    ExactSums<4> sums;
    const double halfDt = 0.5 * model.t.dtPrev;
    double maxPen = 0;
    int count = 0;
    if (dt <= 0 && !first) return;
    if (int(prevFace_.extent(0)) != n) allocateHistory();
    auto pface = prevFace_;
    auto pN = prevN_;
    auto pF = prevF_;
    auto lastGap = lastGap_;
    auto offset = offset_;
    // At t = 0 an initial penetration is pushed out ('Initial Penetration'), not absorbed.
    const bool history = !first;
    auto nv = N.v;  // v^{n-1/2}: the velocity that moved the nodes over the step just ended
    Kokkos::parallel_reduce(
        "shrike::contact_nodes_to_surface", RangePolicy(0, n),
        KOKKOS_LAMBDA(int s, ExactSums<4>& q, int& cnt, double& mx) {
          const int i = sn(s);
          // theory.md eq. (56): the work over the step just ended of the force at its start.
          if (pface(s) >= 0) {
            const double vh[3] = {nv(i, 0), nv(i, 1), nv(i, 2)};
            const double Np[4] = {pN(s, 0), pN(s, 1), pN(s, 2), pN(s, 3)};
            double vrel[3];
            relativeVelocity(vh, nv, F, pface(s), Np, vrel);
            q[3] += -(halfDt * (pF(s, 0) * vrel[0] + pF(s, 1) * vrel[1] + pF(s, 2) * vrel[2]));
            pface(s) = -1;
          }
          // A node without mass (its elements turned into particles, theory.md §4.6) has
          // nothing to push: a force on it would have no reaction in its motion.
          const auto leave = [&]() { lastGap(s) = 0, offset(s) = 0; };
          if (cs(s) == cs(s + 1) || !live(s) || !(m(i) > 0)) return leave();
          const double p[3] = {nx(i, 0), nx(i, 1), nx(i, 2)};
          const FaceHit hit = findPenetratedFace(F, nx, cf, cs(s), cs(s + 1), p, sr(s), true);
          if (hit.face < 0) return leave();
          const int best = hit.face;
          double Nq[4];
          quadShape(hit.xi, hit.eta, Nq);
          const double mu = reducedMass(m(i), m, F, best, Nq);  // theory.md eq. (55)
          const double k = penaltyStiffness(opt, F, best, mu, dtk);
          // Relative velocity of the slave node against the face point (damping, friction).
          const double vi[3] = {nvs(i, 0), nvs(i, 1), nvs(i, 2)};
          double vr[3];
          relativeVelocity(vi, nvs, F, best, Nq, vr);
          // ... and at the half step, v^{n-1/2} (the contact history and the work).
          const double vh[3] = {nv(i, 0), nv(i, 1), nv(i, 2)};
          double vrel[3];
          relativeVelocity(vh, nv, F, best, Nq, vrel);
          // theory.md eq. (52b): a gap that deepened beyond twice the relative approach over
          // the step (a node met by a face it was already behind) is kept out of the spring as
          // an offset, which rises with the gap as the node leaves.
          double g = hit.g;
          const double o =
              contactHistoryOffset(g, lastGap(s), offset(s), hit.n, vr, vrel, dt, history);
          lastGap(s) = g, offset(s) = o;
          g -= o;
          if (!(g < 0)) return;
          const double fn = normalForce(opt, k, g, mu, hit.n, vr);  // >= 0
          double Fs[3] = {fn * hit.n[0], fn * hit.n[1], fn * hit.n[2]};
          addFriction(opt, fn, hit.n, vr, m(i), dt, Fs);
          // F on the slave node, -N_a F on the face's nodes: added from the records below, in
          // the order of the slaves on every rank (Model::addNodeLoads).
          // Force on the master parts.
          const double w = double(smas(s)) - double(fmas(best));
          for (int d = 0; d < 3; ++d) q[d] += w * Fs[d];
          // ... and the work of this force over the same step (eq. (56)).
          q[3] += -(halfDt * (Fs[0] * vrel[0] + Fs[1] * vrel[1] + Fs[2] * vrel[2]));
          pface(s) = best;
          for (int corner = 0; corner < 4; ++corner) pN(s, corner) = Nq[corner];
          for (int d = 0; d < 3; ++d) pF(s, d) = Fs[d];
          mx = -g > mx ? -g : mx;
          cnt += 1;
        },
        ExactReducer<ExactSums<4>>(sums), count, Kokkos::Max<double>(maxPen));
    if (n == 0 || count == 0) maxPen = 0;
    // F on the slave node and -N_a F on the face's, in the order of the slaves on every rank
    // (the slave list is the same on every rank).
    c.gather(contactLoads(model, F_, n, prevFace_, prevN_, prevF_, nullptr, &slaveNode_).data);
    const ExactSum f[3] = {sums[0], sums[1], sums[2]};
    // Minus the work of the contact forces over the step just ended, ½ (F^{n-1} + F^n) . dx_rel
    // with dx_rel = v_rel^{n-1/2} dt (eq. (56)).
    ExactSum dE = sums[3];
    dE += pendingWork_;  // the work settled before the surface changed (settleWork)
    pendingWork_ = ExactSum();
    std::vector<ExactSum> totals;
    std::vector<double> largest;
    diag_.declare(totals, largest, f, dE, count, maxPen);
    c.sum(std::move(totals));
    c.max(std::move(largest));
  }

 private:
  Params p_;
  std::string name_;
  PenaltyOptions opt_;
  bool symmetric_, self_, eroding_;
  FaceSet F_;
  ErodingSurface erosion_;         // theory.md §5.5
  std::vector<char> isSlavePart_;  // eroding: per part, a slave part
  IntView slaveLive_;              // per slave: 1 while it belongs to a live element
  ExactSum pendingWork_;           // settleWork's sum, for the next energy update
  Kokkos::View<int**, Layout, HostSpace> faceNodes_;
  std::vector<char> faceIsSlave_, pass1_, pass2_, treated_;  // treated_: by this rank
  std::vector<std::vector<int>> ring_;  // per slave: its node and its faces' nodes, sorted
  IntView slaveNode_, faceMaster_, slaveMaster_;
  bool selfOnly_ = false;
  ScalarView slaveRadius_;
  double stiffnessDt_ = 0, depth_ = 0;
  // The last step's force on each slave, its face and shape functions (contact energy).
  IntView prevFace_;
  Kokkos::View<double* [4], Layout, MemSpace> prevN_;
  Vec3View prevF_;
  ScalarView lastGap_, offset_;  // theory.md eq. (52b): per slave, g^{n-1} (0 out of contact), o
  IntView candStart_, candFace_;
  mutable std::vector<int> countedSlaves_;  // historyRows: the slaves of its keys
  int numSlaves_ = 0, stepsSinceSearch_ = 0;
  bool initialised_ = false;
  ContactStages stages_;  // the contact phase's stages (runStage)
  friend struct contact::ContactStages;
  Diagnostics diag_;
};

}  // namespace

SHRIKE_REGISTER(ContactInterface, NodeSurfaceContact, "Nodes to Surface",
                "Penalty contact of the exterior nodes of FE parts, side sets or node sets "
                "(slaves) with the exterior faces of FE parts or side sets (masters: solids, "
                "two-sided shells, rigid bodies), optionally symmetric and with self-contact; "
                "theory.md §5.4.")

}  // namespace shrike
