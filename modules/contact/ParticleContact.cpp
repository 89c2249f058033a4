// Contact type "Particles to Surface" (theory.md §5): penalty node-to-face contact with SPH
// particles as the slave "nodes" and the exterior faces of FE parts or of Exodus side sets
// (solids, shells, rigid bodies) as the master faces. A bucket search every few steps lists, for
// each particle, the faces it may touch before the next search; every step each particle is
// projected onto its candidate faces and, where it is closer than its contact thickness, pushed out
// along the face normal by a penalty force whose reaction goes to the face's nodes by the shape
// functions. The face set, projection, stiffness, friction, search and diagnostics are
// ContactCommon's.
#include <Kokkos_ScatterView.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/io/Checkpoint.hpp"
#include "modules/contact/ContactCommon.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace {

using namespace contact;

class ParticleSurfaceContact : public ContactInterface {
 public:
  static Spec spec() {
    Spec s;
    s.strings("Slave Parts", {},
              "SPH parts whose particles are the slaves (empty: every SPH part)");
    s.strings("Master Parts", {},
              "FE parts whose exterior faces are the masters (this or 'Master Side Sets' is "
              "required)");
    s.strings("Master Side Sets", {},
              "Exodus side sets (names or ids) whose faces are masters too, e.g. to restrict the "
              "contact to part of a boundary (LS-DYNA *SET_SEGMENT): exterior faces of Solid or "
              "Shell parts' blocks, oriented outward as the parts' faces");
    s.boolean("Eroding", false,
              "eroding master surface (LS-DYNA *CONTACT_ERODING_NODES_TO_SURFACE): when an "
              "element of a master part erodes, its faces leave the surface and the faces it "
              "shared with live elements join it, at once (theory.md §5.5); 'Master Parts' only");
    addPenaltySpec(s,
                   "s of the soft-constraint stiffness s m / dt^2 (LS-DYNA SOFT = 1, SOFSCL); the "
                   "only term for rigid masters");
    s.real("Thickness Scale", 1.0, "",
           "contact thickness of a particle = scale x half its spacing (V^(1/3) / 2)")
        .positive();
    s.string("Initial Penetration", "Report",
             "what to do with particles inside a master at t = 0: 'Report' (count and largest "
             "depth printed; the penalty pushes them out) or 'Error' (stop before the run)")
        .oneOf({"Report", "Error"});
    s.real("Probe Radius", 0.0, "mm",
           "pressure probe: the normal contact force of the particles whose contact point lies "
           "within this distance of 'Probe Center' (measured in the face's plane), over the "
           "disc's area, every step; the history gets its value and its largest value so far "
           "(columns _probe_pressure, _probe_peak). 0: no probe")
        .nonNegative();
    s.vec3("Probe Center", {0, 0, 0}, "mm",
           "the pressure probe's centre, a point on the master surface");
    s.real("Probe Fraction", 1.0, "",
           "the part of the probe's disc inside the model: its area is this times pi r^2 (0.5 "
           "for a half model cut through the centre, 0.25 for a quarter model)")
        .min(0, true)
        .max(1);
    return s;
  }

  explicit ParticleSurfaceContact(const Params& p)
      : p_(p),
        name_(p.name()),
        opt_(penaltyOptions(p)),
        thick_(p.real("Thickness Scale")),
        probeRadius_(p.real("Probe Radius")),
        probeCenter_(p.vec3("Probe Center")),
        probeFraction_(p.real("Probe Fraction")),
        eroding_(p.boolean("Eroding")),
        id_(int(std::hash<std::string>{}(p.name()) & 0x3fffffff) + 1) {
    if (p.strings("Master Parts").empty() && p.strings("Master Side Sets").empty())
      p.fail("'Master Parts' must name at least one FE part (or 'Master Side Sets' a side set)");
    if (eroding_ && !p.strings("Master Side Sets").empty())
      p.fail(
          "'Eroding' needs the masters as 'Master Parts': a side set's faces cannot follow "
          "the erosion (remove 'Master Side Sets' or set 'Eroding' to false)");
  }

  void prepare(Model& model) override {
    if (eroding_) ErodingSurface::prepare(model, masterParts(model));
  }

  std::string name() const override { return "contact " + name_; }
  std::vector<Phase> phases() const override { return {Phase::Contact, Phase::Update}; }

  void setup(Model& model) override {
    auto names = p_.strings("Slave Parts");
    slavePart_.assign(model.partNames.size(), names.empty() ? 1 : 0);
    for (const auto& n : names) {
      const int part = partIndex(model, n, p_, "Slave Parts");
      for (const auto& E : model.elements)
        if (E.part == part)
          p_.fail("'Slave Parts' names '" + n +
                  "', which is an FE part: slaves of "
                  "'Particles to Surface' are SPH parts (FE parts: 'Nodes to Surface')");
      slavePart_.at(size_t(part)) = 1;
    }
    const std::vector<int> masters = masterParts(model);
    F_ = makeFaceSet(model, masterFaces(model, p_, masters));
    if (eroding_) {
      erosion_.setup(model, masters);
      rebuildSurface(model);
    }
    // Reference density of each material (contact thickness from the particle volume).
    MaterialLibrary& lib = materials(model);
    rho0_ = ScalarView("contact.rho0", size_t(lib.size()));
    auto hr = Kokkos::create_mirror_view(rho0_);
    for (int i = 0; i < lib.size(); ++i) hr(i) = lib[i].density();
    Kokkos::deep_copy(rho0_, hr);
  }

  // The contact phase in stages (ContactStages), and the work of its forces after the
  // positions (Update).
  bool runStage(Phase phase, int stage, Model& model, Collective& c) override {
    if (phase == Phase::Update) {
      addStepWork(model);
      return false;
    }
    return stages_.run(*this, stage, model, c);
  }

  // theory.md §5.5: elements eroded on some rank changed the surface.
  void onErosion(Model& model) { rebuildSurface(model); }

  void addSums(const Model& model, LocalSums& s) const override {
    diag_.addSums(model, s, name_);
    s.column("contact_" + name_ + "_max_pressure", model.rootRank() ? maxPressure_ : 0.0);
    if (probeRadius_ > 0) {
      s.column("contact_" + name_ + "_probe_pressure", model.rootRank() ? probe_ : 0.0);
      s.column("contact_" + name_ + "_probe_peak", model.rootRank() ? probePeak_ : 0.0);
    }
  }

  // Restart: the energy integral (this rank's share), the search schedule and the stiffness
  // step, the last step's values of the history, and the records of the last step's contacts
  // whose work the next step completes (addStepWork). The records are gathered to every rank
  // (a few per contact, none for the free particles) and picked up by particle id at the next
  // step, when the particles are where the restarted run puts them, on any number of ranks.
  // Coulomb friction here keeps no history (it acts on the current sliding velocity).
  void saveState(StateWriter& w, const Model& model) const override {
    diag_.save(w);
    w.gathered("records", ownRecords(model));
    w.values("schedule",
             {double(stepsSinceSearch_), stiffnessDt_, maxPressure_, probe_, probePeak_});
    if (eroding_) {
      w.values("eroded", erosion_.save());
      std::vector<double> g;  // (particle id, block, face key, offset): eq. (72a)
      for (const auto& [id, o] : offsets_)
        g.insert(g.end(), {double(id), double(o.first.first), double(o.first.second), o.second});
      w.values("offsets", g);
    }
  }
  void loadState(const StateReader& r, Model& model) override {
    diag_.load(r);
    if (eroding_) {
      erosion_.load(model, r.values("eroded"));
      rebuildSurface(model);
      const auto g = r.values("offsets");
      if (g.size() % 4 != 0) r.fail("contact '" + name_ + "': malformed offsets");
      offsets_.clear();
      for (size_t k = 0; k < g.size(); k += 4)
        offsets_[(long long)g[k]] = {{int(g[k + 1]), (long long)g[k + 2]}, g[k + 3]};
    }
    restartRecords_ = r.values("records");
    if (restartRecords_.size() % kRecord != 0) r.fail("contact '" + name_ + "': malformed records");
    const auto s = r.values("schedule");
    if (s.size() != 5) r.fail("contact '" + name_ + "': malformed state");
    stepsSinceSearch_ = int(s[0]), stiffnessDt_ = s[1], maxPressure_ = s[2];
    probe_ = s[3], probePeak_ = s[4];
    initialised_ = true;  // no initial-penetration report, no reset of the energy
  }

 private:
  // The search's margin from this rank's largest particle speed and contact radius and the
  // face nodes' largest speed: the maxima over the ranks of these (a Collective) go to search().
  std::vector<double> searchSpeeds(const Model& model) const {
    const auto& P = model.particles;
    const int n = P.numOwned;
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    auto mat = Kokkos::create_mirror_view_and_copy(HostSpace(), P.material);
    auto r0 = Kokkos::create_mirror_view_and_copy(HostSpace(), rho0_);
    double vmax = 0, rmax = 0;
    for (int i = 0; i < n; ++i) {
      vmax = std::max(vmax, std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2)));
      rmax = std::max(rmax, 0.5 * thick_ * std::cbrt(m(i) / r0(mat(i))));
    }
    return {vmax, rmax, largestFaceNodeSpeed(F_, model.nodes.v)};
  }

  // theory.md §5.3: each particle lists the faces whose box, grown by the search margin,
  // holds it. The margin covers the relative motion until the next search; `g` are the
  // largest speeds over the ranks of searchSpeeds().
  // stages_.keepSchedule (the extra search after a restart): new candidates, but the schedule and
  // the stiffness step stay those of the uninterrupted run.
  void search(Model& model, const std::vector<double>& g) {
    const bool keepSchedule = stages_.keepSchedule;
    if (!keepSchedule) stepsSinceSearch_ = 0;
    const auto& P = model.particles;
    const int n = P.numOwned;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
    auto fh = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.halfThickness);
    double hmax = 0;
    for (int k = 0; k < F_.count; ++k) hmax = std::max(hmax, fh(k));
    const double vmax = g[0], rmax = g[1];
    const double vnode = g[2];
    // The stable step, not the step just taken: the last step of a run, shortened to land on
    // the end time, must not make the soft stiffness s m / dt^2 of the next steps (and of the
    // final history row) larger. The largest of the searches so far (theory.md §5.4, as for
    // nodes): a spring that stiffens while a particle is loaded puts ½ Δk g² into the model
    // (the hybrid bird's step falls 5 times once its particles set it).
    const double dt = model.t.dtStable > 0 ? model.t.dtStable : (model.t.dt > 0 ? model.t.dt : 0.0);
    if (dt > 0 && !keepSchedule) stiffnessDt_ = std::max(stiffnessDt_, dt);
    // Fast projectiles: the relative motion over the search interval (with a 2x allowance for
    // a growing step) is inside the margin, so a particle cannot cross a face unlisted.
    const double margin = 2 * rmax + hmax + 2.0 * (vmax + vnode) * dt * opt_.interval;
    std::vector<double> pts(3 * size_t(n));
    std::vector<char> active(static_cast<size_t>(n));
    // Only active particles are searched: eroded and deactivated ones never touch again, and a
    // dormant one (theory.md §4.6) is woken at a conversion, which is followed by a re-sort and
    // so by a search.
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) pts[3 * size_t(i) + size_t(d)] = x(i, d);
      active[size_t(i)] = slavePart_[size_t(part(i))] && st(i) == kActive;
    }
    bucketCandidates(F_, model.nodes.x, pts, active, margin, {}, candStart_, candFace_);
    numSlaves_ = n;
  }

 public:  // the functions that hold kernels: CUDA takes no device lambda in a private member
  // theory.md eqs. (50)-(54): gap, penalty force, friction, reaction on the face nodes.
  // Declares in `c` this rank's totals (force, count, probe force; largest penetration and
  // pressure) and load records (and the first-contact offsets of an eroding surface) for
  // applyTotals.
  void computeForces(Model& model, bool first, Collective& c) {
    auto& P = model.particles;
    auto& N = model.nodes;
    const int n = numSlaves_;
    auto x = P.x;
    auto vs = P.vs;
    auto a = P.a;
    auto m = P.m;
    auto st = P.status;
    auto mat = P.material;
    auto nx = N.x;
    auto nvs = N.vs;
    const FaceSet F = F_;
    auto cs = candStart_;
    auto cf = candFace_;
    auto rho0 = rho0_;
    auto nm = N.m;
    const double dt = model.t.dt > 0 ? model.t.dt : 0.0;
    const PenaltyOptions opt = opt_;
    const double thick = thick_;
    // The soft stiffness s m / dt^2 with the step of the last search, not the current one: a
    // step shortened to land on an output or end time must not make the contact stiffer.
    const double dtk = stiffnessDt_ > 0 ? stiffnessDt_ : dt;
    ExactSums<4> sums;  // force on the masters (3), probe force: exact (theory.md §6.4)
    double maxPen = 0;
    int count = 0;
    const double pr2 = probeRadius_ * probeRadius_;
    const double pc[3] = {probeCenter_[0], probeCenter_[1], probeCenter_[2]};
    if (dt <= 0 && !first) {
      recCount_ = 0;  // no forces this step: no work for addStepWork
      return;
    }
    if (int(pen_.extent(0)) < n) pen_ = ScalarView("contact.penetration", size_t(n));
    if (int(pres_.extent(0)) < n) pres_ = ScalarView("contact.pressure", size_t(n));
    if (int(recFace_.extent(0)) < n) allocateRecords(n);
    if (eroding_) placeOffsets(model, n);
    auto hface = hitFace_;
    auto hgap = hitGap_;
    auto offF = offFace_;
    auto off = offset_;
    auto exposed = exposedView_;
    const bool offsets = eroding_;
    auto rface = recFace_;
    auto rN = recN_;
    auto rF = recF_;
    auto rV = recVr_;
    auto vh = P.v;
    auto nvh = N.v;
    auto penv = pen_;
    auto presv = pres_;
    auto pp = P.p;
    auto cOwner = P.contactOwner;
    auto cGap = P.contactGap;
    auto cOff = P.contactOffset;
    const int me = id_;
    // At t = 0 an initial penetration is pushed out ('Initial Penetration'), not absorbed.
    const bool history = !first;
    Kokkos::parallel_reduce(
        "shrike::contact_particles_to_surface", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, ExactSums<4>& q, int& cnt) {
          penv(i) = 0;
          presv(i) = -1e300;
          rface(i) = -1;
          if (offsets) hface(i) = -1;
          // The contact history is this interface's if no other holds the particle.
          const bool mine = cOwner(i) == me || cOwner(i) == 0;
          const auto leave = [&]() {
            if (cOwner(i) == me) cOwner(i) = 0, cGap(i) = 0, cOff(i) = 0;
          };
          if (st(i) != 0) return leave();
          const double r = 0.5 * thick * kmath::cbrt(m(i) / rho0(mat(i)));
          const double p[3] = {x(i, 0), x(i, 1), x(i, 2)};
          const FaceHit hit = findPenetratedFace(F, nx, cf, cs(i), cs(i + 1), p, r);
          if (hit.face < 0) return leave();
          const int best = hit.face;
          // theory.md eq. (72a): on a face exposed by erosion, the penetration a particle
          // has when it first meets the face is its zero.
          double g = hit.g;
          if (offsets) {
            hface(i) = best, hgap(i) = hit.g;
            if (exposed(best)) g = offF(i) == best ? hit.g - off(i) : 0.0;
          }
          if (!(g < 0)) return leave();
          double Nq[4];
          quadShape(hit.xi, hit.eta, Nq);
          // The reduced mass of the particle and the face point (theory.md eq. (55)): a heavy
          // particle on the light face nodes of a converting solid.
          const double mu = reducedMass(m(i), nm, F, best, Nq);
          const double k = penaltyStiffness(opt, F, best, mu, dtk);
          // Relative velocity of the particle against the face point (integer time and half
          // step).
          const double vp[3] = {vs(i, 0), vs(i, 1), vs(i, 2)};
          double vr[3];
          relativeVelocity(vp, nvs, F, best, Nq, vr);
          const double vh0[3] = {vh(i, 0), vh(i, 1), vh(i, 2)};
          double vrh[3];
          relativeVelocity(vh0, nvh, F, best, Nq, vrh);
          if (mine) {
            // theory.md eq. (52b): the gap can deepen by the relative approach over the step
            // (twice it, for the step's change); a deeper jump (a particle met by a face it was
            // already behind) is not loaded into the spring but kept as an offset, which rises
            // with the gap as the particle leaves.
            const bool held = cOwner(i) == me;
            const double o = contactHistoryOffset(g, held ? cGap(i) : 0.0, held ? cOff(i) : 0.0,
                                                  hit.n, vr, vrh, dt, history);
            cOwner(i) = me, cGap(i) = g, cOff(i) = o;
            g -= o;
            if (!(g < 0)) return;
          }
          const double fn = normalForce(opt, k, g, mu, hit.n, vr);  // >= 0
          double Fp[3] = {fn * hit.n[0], fn * hit.n[1], fn * hit.n[2]};
          addFriction(opt, fn, hit.n, vr, m(i), dt, Fp);
          for (int d = 0; d < 3; ++d) a(i, d) += Fp[d] / m(i);
          // The reaction on the face's nodes is added from the records below, in the order of
          // the particles' ids on every rank (Model::addNodeLoads).
          for (int d = 0; d < 3; ++d) q[d] += -Fp[d];
          penv(i) = -g;
          presv(i) = pp(i);
          // The record for this step's work (addStepWork): face, shape functions, force and
          // the half-step relative velocity v^{n-1/2}.
          rface(i) = best;
          for (int corner = 0; corner < 4; ++corner) rN(i, corner) = Nq[corner];
          for (int d = 0; d < 3; ++d) rF(i, d) = Fp[d], rV(i, d) = vrh[d];
          cnt += 1;
          if (pr2 > 0) {
            // The probe: the particle's offset from the centre, in the face's plane.
            double d[3] = {p[0] - pc[0], p[1] - pc[1], p[2] - pc[2]};
            const double dn = d[0] * hit.n[0] + d[1] * hit.n[1] + d[2] * hit.n[2];
            for (int comp = 0; comp < 3; ++comp) d[comp] -= dn * hit.n[comp];
            if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= pr2) q[3] += fn;
          }
        },
        ExactReducer<ExactSums<4>>(sums), count);
    Kokkos::parallel_reduce(
        "shrike::contact_largest_penetration", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, double& mx) { mx = penv(i) > mx ? penv(i) : mx; },
        Kokkos::Max<double>(maxPen));
    if (n == 0) maxPen = 0;
    double maxP = -1e300;
    Kokkos::parallel_reduce(
        "shrike::contact_largest_pressure", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, double& mx) { mx = presv(i) > mx ? presv(i) : mx; },
        Kokkos::Max<double>(maxP));
    // The reactions on the face's nodes, in the order of the particles' ids on every rank.
    c.gather(
        contactLoads(model, F_, n, recFace_, recN_, recF_, &model.particles.gid, nullptr).data);
    if (eroding_) c.gather(offsetRecords(model, n));
    const ExactSum f[3] = {sums[0], sums[1], sums[2]};
    recCount_ = n;
    // The contact energy (eq. (54)) gets this step's work in addStepWork.
    std::vector<ExactSum> totals;
    std::vector<double> largest;
    diag_.declare(totals, largest, f, ExactSum(), count, maxPen);
    totals.push_back(sums[3]);
    largest.push_back(maxP);
    c.sum(std::move(totals));
    c.max(std::move(largest));
  }

  // The step's totals over the ranks (computeForces): the reactions into the nodes' contact
  // forces, the diagnostics, the largest pressure and the probe.
  void applyTotals(Model& model, const Collective& c) {
    model.addNodeLoads(c.records(0), model.nodes.fc);
    if (eroding_) setOffsets(c.records(1));
    const auto& sums = c.sums();
    const auto& mx = c.maxima();
    diag_.apply(sums, mx, stages_.first);
    maxPressure_ = mx[Diagnostics::kMaxima] > -1e299 ? mx[Diagnostics::kMaxima] : 0.0;
    if (probeRadius_ > 0) {
      // theory.md §5.6: the probe pressure, sampled every step so that its peak is not missed
      // between output times.
      const double pr2 = probeRadius_ * probeRadius_;
      probe_ = sums[Diagnostics::kSums].value() / (probeFraction_ * M_PI * pr2);
      probePeak_ = std::max(probePeak_, probe_);
    }
    if (stages_.first) diag_.reportInitial(model, p_, name_, "particle(s)");
  }

  // theory.md eq. (54): the work of this step's contact forces F^n over the step, with the mean
  // of the half-step relative velocities, (v^{n-1/2} + v^{n+1/2}) / 2 dt^n: the central
  // difference's exact work (its kinetic energy changes by F^n . (v^{n-1/2} + v^{n+1/2}) / 2
  // dt^n), run after the positions (Update), when v holds v^{n+1/2}.
  void addStepWork(Model& model) {
    if (!restartRecords_.empty()) placeRecords(model);
    if (!initialised_ || recCount_ == 0) return;
    const double dtn = 0.5 * (model.t.dtPrev + model.t.dt);
    auto rface = recFace_;
    auto rN = recN_;
    auto rF = recF_;
    auto rV = recVr_;
    auto v = model.particles.v;
    auto nv = model.nodes.v;
    const FaceSet F = F_;
    ExactSum work;  // minus the work: one exact term per particle (theory.md §6.4)
    Kokkos::parallel_reduce(
        "shrike::contact_particles_step_work", RangePolicy(0, recCount_),
        KOKKOS_LAMBDA(int i, ExactSum& w) {
          const int f = rface(i);
          if (f < 0) return;
          const double Nq[4] = {rN(i, 0), rN(i, 1), rN(i, 2), rN(i, 3)};
          const double vp[3] = {v(i, 0), v(i, 1), v(i, 2)};
          double vr[3];
          relativeVelocity(vp, nv, F, f, Nq, vr);
          double p = 0;
          for (int d = 0; d < 3; ++d) p += rF(i, d) * 0.5 * (rV(i, d) + vr[d]);
          w += -(p * dtn);
        },
        ExactReducer<ExactSum>(work));
    diag_.energy += work;
  }

 private:
  // theory.md §5.5: the surface after new erosions; the faces' identities and exposure.
  void rebuildSurface(Model& model) {
    F_ = erosion_.faces(model);
    faceOfKey_.clear();
    for (int f = 0; f < F_.count; ++f) faceOfKey_[erosion_.keys()[size_t(f)]] = f;
    exposedView_ = IntView("contact.exposed", size_t(F_.count));
    auto h = Kokkos::create_mirror_view(exposedView_);
    for (int f = 0; f < F_.count; ++f) h(f) = erosion_.exposed()[size_t(f)];
    Kokkos::deep_copy(exposedView_, h);
  }

  // eq. (72a): each owned particle's offset on its exposed face (by particle id, from the
  // global list), for the force kernel.
  void placeOffsets(Model& model, int n) {
    if (int(hitFace_.extent(0)) < n) {
      hitFace_ = IntView("contact.hit_face", size_t(n)),
      hitGap_ = ScalarView("contact.hit_gap", size_t(n));
      offFace_ = IntView("contact.offset_face", size_t(n)),
      offset_ = ScalarView("contact.offset", size_t(n));
    }
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.gid);
    auto hf = Kokkos::create_mirror_view(offFace_);
    auto ho = Kokkos::create_mirror_view(offset_);
    for (int i = 0; i < n; ++i) {
      hf(i) = -1, ho(i) = 0;
      const auto it = offsets_.find((long long)gid(i));
      if (it == offsets_.end()) continue;
      const auto f = faceOfKey_.find(it->second.first);
      if (f == faceOfKey_.end()) continue;  // the face has left the surface
      hf(i) = f->second, ho(i) = it->second.second;
    }
    Kokkos::deep_copy(offFace_, hf), Kokkos::deep_copy(offset_, ho);
  }

  // eq. (72a): after the forces, the particles on exposed faces keep their offset (a new
  // contact: its penetration now), which only rises as they leave: this rank's records, for
  // every rank (setOffsets).
  std::vector<double> offsetRecords(const Model& model, int n) const {
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.gid);
    auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), hitFace_);
    auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), hitGap_);
    auto of = Kokkos::create_mirror_view_and_copy(HostSpace(), offFace_);
    auto ov = Kokkos::create_mirror_view_and_copy(HostSpace(), offset_);
    std::vector<double> mine;
    for (int i = 0; i < n; ++i) {
      const int f = hf(i);
      if (f < 0 || !erosion_.exposed()[size_t(f)]) continue;
      const double o = of(i) == f ? std::min(0.0, std::max(ov(i), hg(i))) : hg(i);
      if (!(o < 0)) continue;
      const auto& key = erosion_.keys()[size_t(f)];
      mine.insert(mine.end(), {double(gid(i)), double(key.first), double(key.second), o});
    }
    return mine;
  }
  void setOffsets(const std::vector<double>& all) {
    offsets_.clear();
    for (size_t k = 0; k + 3 < all.size(); k += 4)
      offsets_[(long long)all[k]] = {{int(all[k + 1]), (long long)all[k + 2]}, all[k + 3]};
  }

  std::vector<int> masterParts(const Model& model) const {
    std::vector<int> masters;
    for (const auto& n : p_.strings("Master Parts"))
      masters.push_back(partIndex(model, n, p_, "Master Parts"));
    return masters;
  }

  // The contact records of this rank's owned particles (face >= 0).
  std::vector<double> ownRecords(const Model& model) const {
    std::vector<double> mine;
    if (recCount_ > 0) {
      auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.gid);
      auto rf = Kokkos::create_mirror_view_and_copy(HostSpace(), recFace_);
      auto rN = Kokkos::create_mirror_view_and_copy(HostSpace(), recN_);
      auto rF = Kokkos::create_mirror_view_and_copy(HostSpace(), recF_);
      auto rV = Kokkos::create_mirror_view_and_copy(HostSpace(), recVr_);
      for (int i = 0; i < recCount_; ++i) {
        if (rf(i) < 0) continue;
        mine.push_back(double(gid(i)));
        mine.push_back(double(rf(i)));
        for (int q = 0; q < 4; ++q) mine.push_back(rN(i, q));
        for (int d = 0; d < 3; ++d) mine.push_back(rF(i, d));
        for (int d = 0; d < 3; ++d) mine.push_back(rV(i, d));
      }
    }
    return mine;
  }

  void allocateRecords(int n) {
    recFace_ = IntView("contact.face", size_t(n));
    recN_ = Kokkos::View<double* [4], Layout, MemSpace>("contact.shape", size_t(n));
    recF_ = Vec3View("contact.force", size_t(n));
    recVr_ = Vec3View("contact.vrel", size_t(n));
  }

  // After a restart: the records of the particles this rank now owns, by particle id.
  void placeRecords(Model& model) {
    const auto& P = model.particles;
    std::unordered_map<long long, size_t> row;
    for (size_t k = 0; k < restartRecords_.size(); k += kRecord)
      row[(long long)restartRecords_[k]] = k;
    const int n = P.numOwned;
    allocateRecords(n);
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
    auto rf = Kokkos::create_mirror_view(recFace_);
    auto rN = Kokkos::create_mirror_view(recN_);
    auto rF = Kokkos::create_mirror_view(recF_);
    auto rV = Kokkos::create_mirror_view(recVr_);
    for (int i = 0; i < n; ++i) {
      rf(i) = -1;
      const auto it = row.find((long long)gid(i));
      if (it == row.end()) continue;
      const double* r = restartRecords_.data() + it->second;
      rf(i) = int(r[1]);
      for (int q = 0; q < 4; ++q) rN(i, q) = r[2 + q];
      for (int d = 0; d < 3; ++d) rF(i, d) = r[6 + d], rV(i, d) = r[9 + d];
    }
    Kokkos::deep_copy(recFace_, rf), Kokkos::deep_copy(recN_, rN);
    Kokkos::deep_copy(recF_, rF), Kokkos::deep_copy(recVr_, rV);
    recCount_ = n;
    restartRecords_.clear();
  }

  Params p_;
  std::string name_;
  PenaltyOptions opt_;
  IntView recFace_;
  Kokkos::View<double* [4], Layout, MemSpace> recN_;
  Vec3View recF_, recVr_;
  int recCount_ = 0;
  std::vector<double> restartRecords_;  // after a restart, until the next step picks them up
  static constexpr int kRecord = 12;    // particle id, face, 4 shape functions, F, v_rel
  double thick_;
  double probeRadius_;
  std::array<double, 3> probeCenter_;
  double probeFraction_;
  double probe_ = 0, probePeak_ = 0;
  std::vector<char> slavePart_;
  FaceSet F_;
  bool eroding_ = false;
  int id_ = 0;  // this interface in the particles' contact history (contactOwner), from its name
  ErodingSurface erosion_;
  // eq. (72a): particle id -> (exposed face's identity, offset <= 0), the same on every rank.
  std::map<long long, std::pair<std::pair<int, long long>, double>> offsets_;
  std::map<std::pair<int, long long>, int> faceOfKey_;
  IntView exposedView_;
  IntView hitFace_, offFace_;  // this step's face of each slave, its raw gap; its offset's face
  ScalarView hitGap_, offset_;
  ScalarView rho0_;
  double stiffnessDt_ = 0;
  IntView candStart_, candFace_;
  ScalarView pen_, pres_;
  int numSlaves_ = 0, stepsSinceSearch_ = 0;
  bool initialised_ = false;
  ContactStages stages_;  // the contact phase's stages (runStage)
  friend struct contact::ContactStages;
  Diagnostics diag_;
  double maxPressure_ = 0;
};

}  // namespace

SHRIKE_REGISTER(ContactInterface, ParticleSurfaceContact, "Particles to Surface",
                "Penalty contact of SPH particles (slaves) with the exterior faces of FE parts "
                "or of Exodus side sets (masters: solids, two-sided shells, rigid bodies); "
                "theory.md §5.")

}  // namespace shrike
