#include "core/Scheduler.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <type_traits>
#include <sstream>

#include "core/CellGrid.hpp"
#include "core/Comm.hpp"
#include "core/Error.hpp"

namespace shrike {

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::Neighbours:
      return "neighbours";
    case Phase::Rates:
      return "rates";
    case Phase::Materials:
      return "materials";
    case Phase::Forces:
      return "forces";
    case Phase::Contact:
      return "contact";
    case Phase::Constraints:
      return "constraints";
    case Phase::Update:
      return "update";
  }
  return "?";
}

Scheduler::Scheduler() {
  for (int p = 0; p < kNumPhases; ++p) timer(phaseName(Phase(p)));
  timer("halo");
  timer("integrate");
  timer("migrate");
}

Timer& Scheduler::timer(const std::string& name) {
  for (auto& t : timers_)
    if (t.name == name) return t;
  timers_.push_back({name, 0, 0});
  return timers_.back();
}

void Scheduler::add(std::shared_ptr<Component> c) {
  for (Phase p : c->phases()) byPhase_[int(p)].push_back(c.get());
  for (const auto& [p, g] : c->ghostFields()) {
    auto& needs = ghostNeeds_[int(p)];
    if (std::find(needs.begin(), needs.end(), g) == needs.end()) needs.push_back(g);
    std::sort(needs.begin(), needs.end());
  }
  components_.push_back(std::move(c));
}

void Scheduler::setTimeStepLimits(double maxStep, double minStep, double scale) {
  maxStep_ = maxStep, minStep_ = minStep, scale_ = scale;
}

void Scheduler::timerRange(std::vector<double>& lo, std::vector<double>& hi) const {
  lo.clear(), hi.clear();
  for (const Timer& t : timers_) hi.push_back(t.seconds), lo.push_back(-t.seconds);
  Comm::world().maxAll(hi);
  Comm::world().maxAll(lo);
  for (double& v : lo) v = -v;
}

void Scheduler::runPhase(Phase p, Model& model) {
  ScopedTimer t(timers_[int(p)]);
  for (Component* c : byPhase_[int(p)]) {
    if (model.preload && !c->preload()) continue;
    // The stages of the component's work, with what each declares combined over the ranks
    // before the next (every rank runs the same stages: core/Collective.hpp).
    Collective all;
    for (int k = 0; c->runStage(p, k, model, all); ++k)
      if (all.declared()) model.combine(all);
  }
}

// Every group a phase reads on ghosts in one exchange: the State and Stress groups the forces
// need travel together (one message and one wait per step fewer than a group at a time).
void Scheduler::refreshFor(Phase p, Model& model) {
  const std::vector<FieldGroup>& groups = ghostNeeds_[int(p)];
  if (groups.empty() || (!exchange_ && mirrors_.empty())) return;
  ScopedTimer t(timer("halo"));
  if (exchange_) exchange_->refresh(groups, model);
  if (!mirrors_.empty())
    for (FieldGroup g : groups) mirrors_.refresh(g, model.particles);
}

void Scheduler::addMirrorPlane(const MirrorPlane& p) {
  if (int(mirrors_.planes().size()) >= ParticleSet::kMaxMirrorPlanes)
    throw InputError("Boundary Conditions: at most " +
                     std::to_string(ParticleSet::kMaxMirrorPlanes) +
                     " 'Symmetry Plane' conditions are supported (the order of a mirror image's "
                     "sums is keyed by the planes it was reflected in)");
  mirrors_.addPlane(p);
}

namespace {
// ParticleSet::key for every item after the halo and the mirrors were built.
void fillOrderKeys(ParticleSet& P, const MirrorGhosts& mirrors) {
  if (P.key.extent(0) < size_t(P.size()))
    P.key = GidView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "particles.key"),
                    size_t(P.capacity()));
  auto key = P.key;
  auto gid = P.gid;
  const int real = P.size() - mirrors.size();
  Kokkos::parallel_for(
      "shrike::order_keys", RangePolicy(0, real),
      KOKKOS_LAMBDA(int i) { key(i) = ParticleSet::orderKey(gid(i)); });
  if (!mirrors.empty()) mirrors.markKeys(key);
}
}  // namespace

// theory.md §6: migrate, sort the owned particles by cell code (the LPOCA order), rebuild the
// halo. Done on every rank at once, when any component's skin is used up.
void Scheduler::rebuild(Model& model) {
  ScopedTimer t(timer("migrate"));
  double range = 0;
  for (const auto& c : components_) range = std::max(range, c->interactionRange(model));
  range = Comm::world().maxAll(range);
  if (exchange_) {
    // The phases' time without the exchanges and the components' reductions, which hold the
    // waiting for other ranks.
    double compute = -model.reductionSeconds();
    for (const Timer& c : timers_)
      if (c.name != "halo" && c.name != "migrate") compute += c.seconds;
    exchange_->noteComputeSeconds(compute);
    exchange_->migrate(model);
  }
  auto& P = model.particles;
  P.numGhost = 0;
  if (P.numOwned > 1 && range > 0) {
    const CellBins bins = binItems(P.x, P.numOwned, range);
    P.permuteOwned(bins.items);
  }
  if (exchange_) exchange_->buildHalo(model, range);
  if (!mirrors_.empty()) mirrors_.build(P, range);
  fillOrderKeys(P, mirrors_);
  model.rebuild = true;
}

// After an exact restart: the halo and mirror ghosts of the last rebuild, built from the
// positions and smoothing lengths of that rebuild (xb, hb: the views are swapped for the build,
// so every ghost gets its owner's fields in their own places), without migrating or sorting.
void Scheduler::rebuildAsBefore(Model& model) {
  ScopedTimer t(timer("migrate"));
  auto& P = model.particles;
  P.numGhost = 0;
  std::swap(P.x, P.xb), std::swap(P.h, P.hb);
  double range = 0;
  for (const auto& c : components_) range = std::max(range, c->interactionRange(model));
  range = Comm::world().maxAll(range);
  if (exchange_) exchange_->buildHalo(model, range);
  if (!mirrors_.empty()) mirrors_.build(P, range);
  std::swap(P.x, P.xb), std::swap(P.h, P.hb);
  // Mirror images were built by reflecting xb; their x and h come from their sources now.
  if (!mirrors_.empty()) mirrors_.refresh(FieldGroup::Kinematics, P);
  fillOrderKeys(P, mirrors_);
  model.rebuild = true;
}

void Scheduler::placeParticles(Model& model, const std::vector<int>& dest) {
  if (exchange_) exchange_->sendTo(model, dest);
}

double Scheduler::stableTimeStep(const Model& model) {
  double dt = maxStep_;
  const Component* limiting = nullptr;
  for (const auto& c : components_) {
    if (model.preload && !c->preload()) continue;
    const double t = c->stableTimeStep(model);
    if (t < dt || (limiting == nullptr && !(t >= dt))) dt = t, limiting = c.get();
  }
  const double local = dt * scale_;
  dt = Comm::world().minAll(local);
  if (!(dt >= minStep_) || !std::isfinite(dt)) {
    // Every rank is here (dt is global); the rank holding the smallest step names its item.
    std::string item;
    if (!(local > dt)) {
      std::ostringstream s;
      if (limiting) {
        s << "; the step is limited by " << limiting->name();
        const std::string what = limiting->timeStepItem(model);
        if (!what.empty()) s << " at " << what;
      } else {
        s << "; the step is 'Max Time Step'";
      }
      item = s.str();
    }
    item = Comm::world().firstMessage(item);
    std::ostringstream s;
    s << "time step collapsed to " << dt << " (below Shrike/Time/Min Time Step = " << minStep_
      << ") at step " << model.t.step << ", time " << model.t.time << item;
    throw RunError(s.str(), true);
  }
  return dt;
}

// theory.md §8, phases 1-6: the state at x^n, v^{n-1/2} gives a^n.
void Scheduler::computeForces(Model& model) {
  bool stale = model.t.step == 0 && model.t.dtPrev == 0;
  if (!model.preload)
    for (const auto& c : components_) {
      Collective all;
      bool converted = false;
      for (int k = 0; c->convertItems(k, model, all, converted); ++k)
        if (all.declared()) model.combine(all);
      stale = converted || stale;
    }
  for (const auto& c : components_)
    stale = stale || ((!model.preload || c->preload()) && c->needsRebuild(model));
  model.rebuild = false;
  stale = Comm::world().anyAll(stale);
  // After a restart: rebuild in any case (the checkpoint holds no halo, no lists), telling the
  // components whether the uninterrupted run would have rebuilt here.
  model.restartRebuild = restartPending_ && !stale;
  model.restartExact = model.restartRebuild && restartExact_;
  if (model.restartExact)
    rebuildAsBefore(model);
  else if (stale || restartPending_)
    rebuild(model);  // fills every field of the new ghosts
  else
    refreshFor(Phase::Neighbours, model);
  restartPending_ = false;
  runPhase(Phase::Neighbours, model);
  if (model.nodes.count > 0) {
    Kokkos::deep_copy(model.nodes.f, 0.0);
    Kokkos::deep_copy(model.nodes.mt, 0.0);
    Kokkos::deep_copy(model.nodes.fc, 0.0);
    Kokkos::deep_copy(model.nodes.fx, 0.0);
    if (model.nodes.slots.extent(0) > 0) Kokkos::deep_copy(model.nodes.slots, 0.0);
  }
  for (Phase p : {Phase::Rates, Phase::Materials, Phase::Forces, Phase::Contact}) {
    refreshFor(p, model);
    runPhase(p, model);
  }
  model.restartRebuild = model.restartExact = false;
  if (model.preload && preloadLoad_) preloadLoad_(model);
  assembleNodes(model);
  checkState(model);
}

namespace {
// The step's kernels are free functions, not the Scheduler's private members: CUDA takes no
// device lambda in a private or protected member function (issue 21 §3).

// theory.md §4.1: f = (f_e + f_x) + f_c, a = f / m (massless nodes: a = 0).
void nodeAccelerations(NodeData& N) {
  auto f = N.f;
  auto fx = N.fx;
  auto fc = N.fc;
  auto a = N.a;
  auto m = N.m;
  Kokkos::parallel_for(
      "shrike::node_acceleration", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        const double inv = m(i) > 0 ? 1 / m(i) : 0.0;
        for (int d = 0; d < 3; ++d) {
          f(i, d) = (f(i, d) + fx(i, d)) + fc(i, d);
          a(i, d) = f(i, d) * inv;
        }
      });
}

// theory.md eq. 20, the velocity half: v^{n+1/2} = v^{n-1/2} + dt^n a^n for the first `owned`
// particles (v^{n-1/2} kept in vs for the extrapolation); the nodes alike, and
// w^{n+1/2} = w^{n-1/2} + dt^n mt^n / Im where they have a rotational inertia (§4.3).
void kickVelocities(ParticleSet& P, int owned, NodeData& N, double dtMid) {
  auto v = P.v;
  auto vs = P.vs;
  auto a = P.a;
  auto status = P.status;
  Kokkos::parallel_for(
      "shrike::integrate_velocities", RangePolicy(0, owned), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) vs(i, d) = v(i, d);  // v^{n-1/2}, kept for the extrapolation
        if (status(i) != kActive) return;
        for (int d = 0; d < 3; ++d) v(i, d) += dtMid * a(i, d);
      });
  if (N.count == 0) return;
  auto nv = N.v;
  auto nvs = N.vs;
  auto na = N.a;
  auto nw = N.w;
  auto nws = N.ws;
  auto mt = N.mt;
  auto Im = N.Im;
  Kokkos::parallel_for(
      "shrike::integrate_node_velocities", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          nvs(i, d) = nv(i, d);
          nv(i, d) += dtMid * na(i, d);
        }
        if (Im(i) > 0) {
          const double inv = 1 / Im(i);
          for (int d = 0; d < 3; ++d) {
            nws(i, d) = nw(i, d);
            nw(i, d) += dtMid * mt(i, d) * inv;
          }
        }
      });
}

// theory.md eq. 20, the position half: x^{n+1} = x^n + dt v^{n+1/2}, and vs becomes
// v^{n+1} = v^{n+1/2} + f (v^{n+1/2} - v^{n-1/2}) with f = (dt/2) / dt^n (the nodes' w alike).
void drift(ParticleSet& P, int owned, NodeData& N, double dt, double f) {
  auto x = P.x;
  auto v = P.v;
  auto vs = P.vs;
  Kokkos::parallel_for(
      "shrike::integrate_positions", RangePolicy(0, owned), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          vs(i, d) = v(i, d) + f * (v(i, d) - vs(i, d));
          x(i, d) += dt * v(i, d);
        }
      });
  if (N.count == 0) return;
  auto nx = N.x;
  auto nv = N.v;
  auto nvs = N.vs;
  auto nw = N.w;
  auto nws = N.ws;
  auto Im = N.Im;
  Kokkos::parallel_for(
      "shrike::integrate_node_positions", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          nvs(i, d) = nv(i, d) + f * (nv(i, d) - nvs(i, d));
          nx(i, d) += dt * nv(i, d);
        }
        if (Im(i) > 0)
          for (int d = 0; d < 3; ++d) nws(i, d) = nw(i, d) + f * (nw(i, d) - nws(i, d));
      });
}
}  // namespace

// theory.md §4.1, §6.4: the nodal force f = f_e + f_x + f_c — the elements' part (on a node
// shared by ranks, its elements' slots added in element order), the body forces and the
// contact — then a = f / m with the lumped mass (rigid-body nodes are moved by their body).
void Scheduler::assembleNodes(Model& model) {
  auto& N = model.nodes;
  if (N.count == 0) return;
  if (nodeExchange_) {
    ScopedTimer t(timer("halo"));
    nodeExchange_->assembleSlots(model);  // fc: every copy has all of it (Model::addNodeLoads)
  }
  nodeAccelerations(N);
}

void Scheduler::initialise(Model& model) {
  model.t.dtPrev = 0;
  Kokkos::deep_copy(model.particles.vs, model.particles.v);
  if (model.nodes.count > 0) {
    Kokkos::deep_copy(model.nodes.vs, model.nodes.v);
    Kokkos::deep_copy(model.nodes.ws, model.nodes.w);
  }
  computeForces(model);
  model.t.dt = model.t.dtStable = stableTimeStep(model);
}

void Scheduler::step(Model& model) {
  advanceVelocities(model);
  advancePositions(model);
}

// Central difference (theory.md eq. 20): v^{n+1/2} = v^{n-1/2} + dt^n a^n with
// dt^n = (dt^{n-1/2} + dt^{n+1/2}) / 2, then x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2}.
void Scheduler::advanceVelocities(Model& model) {
  integrateVelocities(model, 0.5 * (model.t.dtPrev + model.t.dt));
  runPhase(Phase::Constraints, model);
}

void Scheduler::advancePositions(Model& model) {
  const double dt = model.t.dt;
  integratePositions(model, dt);
  runPhase(Phase::Update, model);
  model.t.time += dt;
  model.t.step += 1;
  model.t.dtPrev = dt;
  checkPositions(model);
  computeForces(model);
  model.t.dt = model.t.dtStable = stableTimeStep(model);
}

void Scheduler::integrateVelocities(Model& model, double dtMid) {
  ScopedTimer t(timer("integrate"));
  // The pre-load stage moves FE nodes only: the particles wait for the impact stage.
  const int owned = model.preload ? 0 : model.particles.numOwned;
  kickVelocities(model.particles, owned, model.nodes, dtMid);
}

void Scheduler::integratePositions(Model& model, double dt) {
  ScopedTimer t(timer("integrate"));
  // v^{n+1} = v^{n+1/2} + (dt/2) (v^{n+1/2} - v^{n-1/2}) / dt^n: linear in the constrained
  // half-step velocities, so it honours boundary conditions and conserves momentum.
  const double dtMid = 0.5 * (model.t.dtPrev + dt);
  const double f = dtMid > 0 ? 0.5 * dt / dtMid : 0;
  const int owned = model.preload ? 0 : model.particles.numOwned;
  drift(model.particles, owned, model.nodes, dt, f);
}

LocalSums Scheduler::localSums(const Model& model) const {
  LocalSums s;
  const auto& P = model.particles;
  auto m = P.m;
  auto v = P.vs;
  auto e = P.e;
  // Kinetic energy and momentum at t^n from the integer-time velocity (theory.md §8): the
  // half-step velocity alone would lag the internal energy by half a step. Exact sums of the
  // items' terms (theory.md §6.4): the same bits on any number of ranks.
  ExactSums<6> ps;
  Kokkos::parallel_reduce(
      "shrike::particle_sums", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, ExactSums<6>& q) {
        q[0] += 0.5 * m(i) * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2));
        q[1] += m(i) * e(i);
        q[2] += m(i);
        for (int d = 0; d < 3; ++d) q[3 + d] += m(i) * v(i, d);
      },
      ExactReducer<ExactSums<6>>(ps));
  s.kinetic += ps[0], s.internal += ps[1], s.mass += ps[2];
  for (int d = 0; d < 3; ++d) s.momentum[size_t(d)] += ps[3 + d];
  // FE nodes: each node once over all ranks (its counted copy); rigid bodies add their own.
  const auto& N = model.nodes;
  if (N.count > 0) {
    auto nm = N.m;
    auto nv = N.vs;
    auto counted = N.counted;
    auto body = N.body;
    auto nw = N.ws;
    auto Im = N.Im;
    ExactSums<5> ns;
    Kokkos::parallel_reduce(
        "shrike::node_sums", RangePolicy(0, N.count),
        KOKKOS_LAMBDA(int i, ExactSums<5>& q) {
          if (!counted(i) || body(i) >= 0) return;
          q[0] += 0.5 * nm(i) * (nv(i, 0) * nv(i, 0) + nv(i, 1) * nv(i, 1) + nv(i, 2) * nv(i, 2));
          // Rotational kinetic energy of shell nodes (theory.md §4.3).
          q[0] += 0.5 * Im(i) * (nw(i, 0) * nw(i, 0) + nw(i, 1) * nw(i, 1) + nw(i, 2) * nw(i, 2));
          q[1] += nm(i);
          for (int d = 0; d < 3; ++d) q[2 + d] += nm(i) * nv(i, d);
        },
        ExactReducer<ExactSums<5>>(ns));
    s.kinetic += ns[0], s.mass += ns[1];
    for (int d = 0; d < 3; ++d) s.momentum[size_t(d)] += ns[2 + d];
  }
  s.particles = P.numOwned;
  for (const auto& c : components_) c->addSums(model, s);
  return s;
}

}  // namespace shrike
