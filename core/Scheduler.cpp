#include "core/Scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/CellGrid.hpp"
#include "core/Comm.hpp"
#include "core/Error.hpp"

namespace shrike {

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::Neighbours: return "neighbours";
    case Phase::Rates: return "rates";
    case Phase::Materials: return "materials";
    case Phase::Forces: return "forces";
    case Phase::Contact: return "contact";
    case Phase::Constraints: return "constraints";
    case Phase::Update: return "update";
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

void Scheduler::runPhase(Phase p, Model& model) {
  ScopedTimer t(timers_[int(p)]);
  for (Component* c : byPhase_[int(p)]) c->run(p, model);
}

void Scheduler::refresh(FieldGroup g, Model& model) {
  if (!exchange_ && mirrors_.empty()) return;
  ScopedTimer t(timer("halo"));
  if (exchange_) exchange_->refresh(g, model);
  if (!mirrors_.empty()) mirrors_.refresh(g, model.particles);
}

void Scheduler::refreshFor(Phase p, Model& model) {
  for (FieldGroup g : ghostNeeds_[int(p)]) refresh(g, model);
}

// theory.md §6: migrate, sort the owned particles by cell code (the LPOCA order), rebuild the
// halo. Done on every rank at once, when any component's skin is used up.
void Scheduler::rebuild(Model& model) {
  ScopedTimer t(timer("migrate"));
  double range = 0;
  for (const auto& c : components_) range = std::max(range, c->interactionRange(model));
  range = Comm::world().maxAll(range);
  if (exchange_) exchange_->migrate(model);
  auto& P = model.particles;
  P.numGhost = 0;
  if (P.numOwned > 1 && range > 0) {
    const CellBins bins = binItems(P.x, P.numOwned, range);
    P.permuteOwned(bins.items);
  }
  if (exchange_) exchange_->buildHalo(model, range);
  if (!mirrors_.empty()) mirrors_.build(P, range);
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
  model.rebuild = true;
}

void Scheduler::placeParticles(Model& model, const std::vector<int>& dest) {
  if (exchange_) exchange_->sendTo(model, dest);
}

double Scheduler::stableTimeStep(const Model& model) {
  double dt = maxStep_;
  for (const auto& c : components_) dt = std::min(dt, c->stableTimeStep(model));
  dt = Comm::world().minAll(dt * scale_);
  if (!(dt >= minStep_) || !std::isfinite(dt)) {
    std::ostringstream s;
    s << "time step collapsed to " << dt << " (floor 'Min Time Step' = " << minStep_
      << ") at step " << model.t.step << ", time " << model.t.time;
    throw RunError(s.str());
  }
  return dt;
}

// theory.md §8, phases 1-6: the state at x^n, v^{n-1/2} gives a^n.
void Scheduler::computeForces(Model& model) {
  bool stale = model.t.step == 0 && model.t.dtPrev == 0;
  for (const auto& c : components_) stale = stale || c->needsRebuild(model);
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
  }
  for (Phase p : {Phase::Rates, Phase::Materials, Phase::Forces, Phase::Contact}) {
    refreshFor(p, model);
    runPhase(p, model);
  }
  model.restartRebuild = model.restartExact = false;
  assembleNodes(model);
  checkFinite(model);
}

// A non-finite value in any particle's kinematics or state stops the run, naming the particle
// (issue 8 extends this to every field and a last checkpoint).
void Scheduler::checkFinite(const Model& model) const {
  const auto& P = model.particles;
  auto x = P.x;
  auto v = P.v;
  auto a = P.a;
  auto rho = P.rho;
  auto e = P.e;
  auto p = P.p;
  auto h = P.h;
  int bad = -1;
  Kokkos::parallel_reduce(
      "shrike::check_finite", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, int& b) {
        bool ok = kmath::isfinite(rho(i)) && kmath::isfinite(e(i)) && kmath::isfinite(p(i)) &&
                  kmath::isfinite(h(i));
        for (int d = 0; d < 3; ++d)
          ok = ok && kmath::isfinite(x(i, d)) && kmath::isfinite(v(i, d)) && kmath::isfinite(a(i, d));
        if (!ok && b < 0) b = i;
      },
      Kokkos::Max<int>(bad));
  std::string msg;
  if (bad >= 0) {
    auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
    auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
    auto hr = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
    auto he = Kokkos::create_mirror_view_and_copy(HostSpace(), P.e);
    auto hpr = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
    auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
    auto ha = Kokkos::create_mirror_view_and_copy(HostSpace(), P.a);
    auto hh = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
    std::ostringstream s;
    s << "non-finite value at particle " << hg(bad) << " of part '"
      << model.partNames[size_t(hp(bad))] << "' at step " << model.t.step << ", time "
      << model.t.time << ": x = (" << hx(bad, 0) << ", " << hx(bad, 1) << ", " << hx(bad, 2)
      << "), v = (" << hv(bad, 0) << ", " << hv(bad, 1) << ", " << hv(bad, 2) << "), a = ("
      << ha(bad, 0) << ", " << ha(bad, 1) << ", " << ha(bad, 2) << "), rho = " << hr(bad)
      << ", e = " << he(bad) << ", p = " << hpr(bad) << ", h = " << hh(bad);
    msg = s.str();
  }
  const auto& N = model.nodes;
  if (msg.empty() && N.count > 0) {
    auto nx = N.x;
    auto nv = N.v;
    auto na = N.a;
    auto nw = N.w;
    int badNode = -1;
    Kokkos::parallel_reduce(
        "shrike::check_finite_nodes", RangePolicy(0, N.count),
        KOKKOS_LAMBDA(int i, int& b) {
          bool ok = true;
          for (int d = 0; d < 3; ++d)
            ok = ok && kmath::isfinite(nx(i, d)) && kmath::isfinite(nv(i, d)) &&
                 kmath::isfinite(na(i, d)) && kmath::isfinite(nw(i, d));
          if (!ok && b < 0) b = i;
        },
        Kokkos::Max<int>(badNode));
    if (badNode >= 0) {
      auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
      auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
      auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
      auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
      std::ostringstream s;
      s << "non-finite value at node " << hg(badNode) << " of part '"
        << model.partNames[size_t(hp(badNode))] << "' at step " << model.t.step << ", time "
        << model.t.time << ": x = (" << hx(badNode, 0) << ", " << hx(badNode, 1) << ", "
        << hx(badNode, 2) << "), v = (" << hv(badNode, 0) << ", " << hv(badNode, 1) << ", "
        << hv(badNode, 2) << ")";
      msg = s.str();
    }
  }
  if (Comm::world().anyAll(!msg.empty())) throw RunError(msg.empty() ? "non-finite value on another rank" : msg);
}

// theory.md §4.1: the nodal force assembled from every rank's elements and the contact, then
// a = f / m with the lumped mass (rigid-body nodes are moved by their body, not by a).
void Scheduler::assembleNodes(Model& model) {
  auto& N = model.nodes;
  if (N.count == 0) return;
  if (nodeExchange_) {
    ScopedTimer t(timer("halo"));
    nodeExchange_->sumShared(N.f, model);
    nodeExchange_->sumShared(N.fc, model);
    nodeExchange_->sumShared(N.mt, model);
  }
  auto f = N.f;
  auto a = N.a;
  auto m = N.m;
  Kokkos::parallel_for(
      "shrike::node_acceleration", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        const double inv = m(i) > 0 ? 1 / m(i) : 0.0;
        for (int d = 0; d < 3; ++d) a(i, d) = f(i, d) * inv;
      });
}

void Scheduler::initialise(Model& model) {
  model.t.dtPrev = 0;
  Kokkos::deep_copy(model.particles.vs, model.particles.v);
  if (model.nodes.count > 0) {
    Kokkos::deep_copy(model.nodes.vs, model.nodes.v);
    Kokkos::deep_copy(model.nodes.ws, model.nodes.w);
  }
  computeForces(model);
  model.t.dt = stableTimeStep(model);
}

void Scheduler::step(Model& model) {
  // Central difference (theory.md eq. 20): v^{n+1/2} = v^{n-1/2} + dt^n a^n with
  // dt^n = (dt^{n-1/2} + dt^{n+1/2}) / 2, then x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2}.
  const double dt = model.t.dt;
  integrateVelocities(model, 0.5 * (model.t.dtPrev + dt));
  runPhase(Phase::Constraints, model);
  integratePositions(model, dt);
  runPhase(Phase::Update, model);
  model.t.time += dt;
  model.t.step += 1;
  model.t.dtPrev = dt;
  computeForces(model);
  model.t.dt = stableTimeStep(model);
}

void Scheduler::integrateVelocities(Model& model, double dtMid) {
  ScopedTimer t(timer("integrate"));
  auto& P = model.particles;
  auto v = P.v;
  auto vs = P.vs;
  auto a = P.a;
  auto status = P.status;
  Kokkos::parallel_for(
      "shrike::integrate_velocities", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) vs(i, d) = v(i, d);  // v^{n-1/2}, kept for the extrapolation
        if (status(i) != kActive) return;
        for (int d = 0; d < 3; ++d) v(i, d) += dtMid * a(i, d);
      });
  auto& N = model.nodes;
  if (N.count == 0) return;
  auto nv = N.v;
  auto nvs = N.vs;
  auto na = N.a;
  auto nw = N.w;
  auto nws = N.ws;
  auto mt = N.mt;
  auto Im = N.Im;
  // Rotations (theory.md §4.3): w^{n+1/2} = w^{n-1/2} + dt^n mt^n / Im on nodes with an inertia.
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

void Scheduler::integratePositions(Model& model, double dt) {
  ScopedTimer t(timer("integrate"));
  auto& P = model.particles;
  auto x = P.x;
  auto v = P.v;
  auto vs = P.vs;
  // v^{n+1} = v^{n+1/2} + (dt/2) (v^{n+1/2} - v^{n-1/2}) / dt^n: linear in the constrained
  // half-step velocities, so it honours boundary conditions and conserves momentum.
  const double dtMid = 0.5 * (model.t.dtPrev + dt);
  const double f = dtMid > 0 ? 0.5 * dt / dtMid : 0;
  Kokkos::parallel_for(
      "shrike::integrate_positions", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          vs(i, d) = v(i, d) + f * (v(i, d) - vs(i, d));
          x(i, d) += dt * v(i, d);
        }
      });
  auto& N = model.nodes;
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

GlobalSums Scheduler::localSums(const Model& model) const {
  GlobalSums s;
  const auto& P = model.particles;
  auto m = P.m;
  auto v = P.vs;
  auto e = P.e;
  // Kinetic energy and momentum at t^n from the integer-time velocity (theory.md §8): the
  // half-step velocity alone would lag the internal energy by half a step.
  double ke = 0, ie = 0, mass = 0, px = 0, py = 0, pz = 0;
  Kokkos::parallel_reduce(
      "shrike::particle_sums", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, double& k, double& u, double& mm, double& x, double& y, double& z) {
        k += 0.5 * m(i) * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2));
        u += m(i) * e(i);
        mm += m(i);
        x += m(i) * v(i, 0);
        y += m(i) * v(i, 1);
        z += m(i) * v(i, 2);
      },
      ke, ie, mass, px, py, pz);
  // FE nodes: each node once over all ranks (its counted copy); rigid bodies add their own.
  const auto& N = model.nodes;
  if (N.count > 0) {
    auto nm = N.m;
    auto nv = N.vs;
    auto counted = N.counted;
    auto body = N.body;
    auto nw = N.ws;
    auto Im = N.Im;
    double nke = 0, nmass = 0, nx = 0, ny = 0, nz = 0;
    Kokkos::parallel_reduce(
        "shrike::node_sums", RangePolicy(0, N.count),
        KOKKOS_LAMBDA(int i, double& k, double& mm, double& x, double& y, double& z) {
          if (!counted(i) || body(i) >= 0) return;
          k += 0.5 * nm(i) * (nv(i, 0) * nv(i, 0) + nv(i, 1) * nv(i, 1) + nv(i, 2) * nv(i, 2));
          // Rotational kinetic energy of shell nodes (theory.md §4.3).
          k += 0.5 * Im(i) * (nw(i, 0) * nw(i, 0) + nw(i, 1) * nw(i, 1) + nw(i, 2) * nw(i, 2));
          mm += nm(i);
          x += nm(i) * nv(i, 0);
          y += nm(i) * nv(i, 1);
          z += nm(i) * nv(i, 2);
        },
        nke, nmass, nx, ny, nz);
    ke += nke, mass += nmass, px += nx, py += ny, pz += nz;
  }
  s.kinetic = ke, s.internal = ie, s.mass = mass;
  s.momentum = {px, py, pz};
  s.particles = P.numOwned;
  for (const auto& c : components_) c->addSums(model, s);
  return s;
}

}  // namespace shrike
