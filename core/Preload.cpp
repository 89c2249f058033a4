#include "core/Preload.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/ExactSum.hpp"
#include "core/Model.hpp"
#include "core/Scheduler.hpp"
#include "core/Simulation.hpp"
#include "core/io/Checkpoint.hpp"

namespace shrike {

namespace {

Spec preloadSpec() {
  Spec s(
      "The pre-load stage before the impact (theory.md §4.5): FE parts spinning with a rotor "
      "are relaxed to their steady centrifugally stretched state (dynamic relaxation in the "
      "rotating frame, adaptive viscous damping), then start the run with that state and the "
      "rotation's velocity v = omega x (x - c). LS-DYNA *CONTROL_DYNAMIC_RELAXATION.");
  s.strings("Parts", {},
            "the deformable FE parts (solids, shells) to relax; their nodes tied to a rigid "
            "part or held by 'Velocity' conditions are the supports. Empty: no pre-load");
  s.real("RPM", 0, "1/min", "the rotor's speed (the rigid parts they are tied to must turn at it)")
      .nonNegative();
  s.vec3("Axis", {1, 0, 0}, "", "the rotation axis (normalised)");
  s.vec3("Center", {0, 0, 0}, "mm", "a point of the rotation axis");
  s.real("Tolerance", 1e-3, "",
         "converged when the out-of-balance force of the relaxed nodes falls below this "
         "fraction of the centrifugal load (both as root-sum-square norms, theory.md eq. (70))")
      .positive()
      .max(0.1);
  s.integer("Max Steps", 200000,
            "relaxation steps allowed; the run stops with an error (exit 2) when the tolerance "
            "is not reached within them")
      .min(1);
  s.integer("Report Interval", 2000, "steps between progress lines of the relaxation").min(1);
  s.string("Write State", "",
           "write the relaxed state to this file (HDF5 checkpoint format; a relative path is in "
           "the output directory), for later runs' 'Read State'");
  s.string("Read State", "",
           "read the relaxed state from this file (written by 'Write State' for the same "
           "parts, mesh and rotation; a relative path is from the input file's directory) "
           "instead of relaxing again");
  return s;
}
const bool kSection =
    registerSection("Preload", "the pre-load stage (dynamic relaxation)", preloadSpec);

// `file` relative to the directory `dir` (unless absolute).
std::string resolve(const std::string& file, const std::filesystem::path& dir) {
  if (file.empty()) return file;
  std::filesystem::path p(file);
  if (p.is_relative()) p = dir / p;
  return p.string();
}

// The global sums of the relaxation over the relaxed nodes' counted copies (theory.md eqs.
// (69), (70)): kinetic energy, |r|^2 of the out-of-balance force, |f_c|^2 of the load.
struct Measures {
  double kinetic = 0, residual2 = 0, load2 = 0;
  double uKu = 0, uMu = 0;  // Rayleigh quotient of the displacement u = x - x0 (eq. (69))
  double vKv = 0, vMv = 0;  // ... and of the velocity, the mode the structure moves in
};

}  // namespace

PreloadOptions PreloadOptions::read(const Params& in, const std::string& inputFile,
                                    const std::string& outputDir) {
  const Params p = in.sublist("Preload");
  PreloadOptions o;
  o.parts = p.strings("Parts");
  const bool given = p.given("RPM") || p.given("Write State") || p.given("Read State");
  if (o.parts.empty()) {
    if (given) p.fail("'Parts' is empty: name the FE parts to relax (or leave out 'Preload')");
    return o;
  }
  if (!(p.real("RPM") > 0))
    p.fail("'RPM' must be positive: the pre-load relaxes parts spinning at it");
  o.omega = p.real("RPM") * 2 * M_PI / 60000.0;  // rad/ms
  o.axis = p.vec3("Axis");
  const double n = std::sqrt(o.axis[0] * o.axis[0] + o.axis[1] * o.axis[1] + o.axis[2] * o.axis[2]);
  if (!(n > 0)) p.fail("'Axis' must not be zero");
  for (double& a : o.axis) a /= n;
  o.center = p.vec3("Center");
  o.tolerance = p.real("Tolerance");
  o.maxSteps = p.integer("Max Steps");
  o.reportInterval = p.integer("Report Interval");
  o.writeState = resolve(p.string("Write State"), outputDir);
  o.readState = resolve(p.string("Read State"), std::filesystem::path(inputFile).parent_path());
  if (!o.readState.empty() && !o.writeState.empty())
    p.fail("give 'Read State' or 'Write State', not both (a state read is not relaxed again)");
  return o;
}

namespace {

// The relaxed nodes: deformable (no rigid body: tied nodes are supports) of a relaxed part.
IntView relaxedNodes(Model& model, const PreloadOptions& o, const Params& where,
                     std::vector<int>& ids) {
  auto& N = model.nodes;
  for (const auto& name : o.parts) {
    const auto it = std::find(model.partNames.begin(), model.partNames.end(), name);
    if (it == model.partNames.end())
      where.fail("'Parts': '" + name +
                 "' is not a part of the model. Parts: " + joinQuoted(model.partNames));
    ids.push_back(int(it - model.partNames.begin()));
  }
  IntView free("shrike::preload_free", N.count);
  auto hf = Kokkos::create_mirror_view(free);
  auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
  auto body = Kokkos::create_mirror_view_and_copy(HostSpace(), N.body);
  std::vector<long long> perPart(ids.size(), 0);
  for (int i = 0; i < N.count; ++i) {
    hf(i) = 0;
    for (size_t k = 0; k < ids.size(); ++k)
      if (part(i) == ids[k] && body(i) < 0) hf(i) = 1, ++perPart[k];
  }
  Kokkos::deep_copy(free, hf);
  std::vector<double> counts(perPart.begin(), perPart.end());
  model.sumAll(counts);
  for (size_t k = 0; k < ids.size(); ++k)
    if (!(counts[k] > 0))
      where.fail("'Parts': '" + o.parts[k] +
                 "' has no deformable FE node to relax (the pre-load relaxes solid and shell "
                 "parts with a deformable material; SPH and rigid parts are not relaxed)");
  return free;
}

// The centrifugal force of a node of mass m at x, m omega^2 r_perp (theory.md eq. (68)).
struct CentrifugalForce {
  double w2, a[3], c[3];
  explicit CentrifugalForce(const PreloadOptions& o)
      : w2(o.omega * o.omega),
        a{o.axis[0], o.axis[1], o.axis[2]},
        c{o.center[0], o.center[1], o.center[2]} {}
  KOKKOS_INLINE_FUNCTION void operator()(double m, double x0, double x1, double x2,
                                         double f[3]) const {
    const double r[3] = {x0 - c[0], x1 - c[1], x2 - c[2]};
    const double ra = r[0] * a[0] + r[1] * a[1] + r[2] * a[2];
    for (int d = 0; d < 3; ++d) f[d] = m * w2 * (r[d] - ra * a[d]);
  }
};

// The rotating frame's centrifugal force on the relaxed nodes at their current positions,
// f_c = m omega^2 r_perp (theory.md eq. (68)), into the body-force part fx.
void centrifugal(Model& model, const IntView& free, const PreloadOptions& o) {
  auto& N = model.nodes;
  auto x = N.x;
  auto fx = N.fx;
  auto m = N.m;
  const CentrifugalForce load(o);
  Kokkos::parallel_for(
      "shrike::preload_centrifugal", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        if (!free(i)) return;
        double f[3];
        load(m(i), x(i, 0), x(i, 1), x(i, 2), f);
        for (int d = 0; d < 3; ++d) fx(i, d) += f[d];
      });
}

// After the velocity half step (v holds v^{n-1/2} + dt^n a^n, vs holds v^{n-1/2}): the nodes
// outside the relaxed set stay where they are, and the sums of eqs. (69)-(70).
Measures measure(Model& model, const IntView& free, const PreloadOptions& o,
                 const Vec3View& fPrev) {
  auto& N = model.nodes;
  auto f = N.f;
  const double dtPrev = model.t.dtPrev;
  const double invPrev = dtPrev > 0 ? 1 / dtPrev : 0.0;
  auto x = N.x;
  auto x0 = N.x0;
  auto v = N.v;
  auto vs = N.vs;
  auto w = N.w;
  auto m = N.m;
  auto Im = N.Im;
  auto counted = N.counted;
  const double dtMid = 0.5 * (model.t.dtPrev + model.t.dt);
  const double inv = dtMid > 0 ? 1 / dtMid : 0.0;
  const CentrifugalForce load(o);
  ExactSums<7> s;
  Kokkos::parallel_reduce(
      "shrike::preload_measures", RangePolicy(0, N.count),
      KOKKOS_LAMBDA(int i, ExactSums<7>& acc) {
        if (!free(i)) {
          for (int d = 0; d < 3; ++d) v(i, d) = 0, w(i, d) = 0;
          return;
        }
        // K v dt^{n-1/2} = -(f^n - f^{n-1}) on the free components (eq. (69)).
        double vKv = 0, vMv = 0;
        for (int d = 0; d < 3; ++d) {
          vKv -= vs(i, d) * (f(i, d) - fPrev(i, d)) * invPrev;
          vMv += m(i) * vs(i, d) * vs(i, d);
          fPrev(i, d) = f(i, d);
        }
        if (!counted(i)) return;
        double fl[3];
        load(m(i), x(i, 0), x(i, 1), x(i, 2), fl);
        double ke = 0, r2 = 0, f2 = 0, uKu = 0, uMu = 0;
        for (int d = 0; d < 3; ++d) {
          ke += 0.5 * m(i) * vs(i, d) * vs(i, d) + 0.5 * Im(i) * w(i, d) * w(i, d);
          // The out-of-balance force m a on the free components (a constrained component's
          // velocity did not change): eq. (70).
          const double res = m(i) * (v(i, d) - vs(i, d)) * inv;
          r2 += res * res;
          f2 += fl[d] * fl[d];
          // K u = f_c - r for the linear(ised) structure: eq. (69).
          const double u = x(i, d) - x0(i, d);
          uKu += u * (fl[d] - res);
          uMu += m(i) * u * u;
        }
        acc[0] += ke;
        acc[1] += r2;
        acc[2] += f2;
        acc[3] += uKu;
        acc[4] += uMu;
        acc[5] += vKv;
        acc[6] += vMv;
      },
      ExactReducer<ExactSums<7>>(s));
  std::vector<ExactSum> g = {s[0], s[1], s[2], s[3], s[4], s[5], s[6]};
  model.sumAll(g);
  return {g[0].value(), g[1].value(), g[2].value(), g[3].value(),
          g[4].value(), g[5].value(), g[6].value()};
}

// Viscous damping c v (mass proportional) in the central difference, eq. (69):
// v^{n+1/2} = ((2 - c dt) v^{n-1/2} + 2 dt a^n) / (2 + c dt) on the relaxed nodes.
void damp(Model& model, const IntView& free, double c) {
  auto& N = model.nodes;
  auto v = N.v;
  auto vs = N.vs;
  auto w = N.w;
  auto ws = N.ws;
  auto Im = N.Im;
  const double dtMid = 0.5 * (model.t.dtPrev + model.t.dt);
  const double k0 = (2 - c * dtMid) / (2 + c * dtMid), k1 = 2 / (2 + c * dtMid);
  Kokkos::parallel_for(
      "shrike::preload_damp", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        if (!free(i)) return;
        for (int d = 0; d < 3; ++d) {
          v(i, d) = k0 * vs(i, d) + k1 * (v(i, d) - vs(i, d));
          if (Im(i) > 0) w(i, d) = k0 * ws(i, d) + k1 * (w(i, d) - ws(i, d));
        }
      });
}

// The impact stage's start: the relaxed nodes get the rotation's velocity at their relaxed
// positions (and shells' nodes its angular velocity), the others their initial velocity back.
void startRotation(Model& model, const IntView& free, const PreloadOptions& o, const Vec3View& v0,
                   const Vec3View& w0) {
  auto& N = model.nodes;
  auto x = N.x;
  auto v = N.v;
  auto w = N.w;
  auto Im = N.Im;
  const double W[3] = {o.omega * o.axis[0], o.omega * o.axis[1], o.omega * o.axis[2]};
  const double c0 = o.center[0], c1 = o.center[1], c2 = o.center[2];
  Kokkos::parallel_for(
      "shrike::preload_start_rotation", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
        if (!free(i)) {
          for (int d = 0; d < 3; ++d) v(i, d) = v0(i, d), w(i, d) = w0(i, d);
          return;
        }
        const double r[3] = {x(i, 0) - c0, x(i, 1) - c1, x(i, 2) - c2};
        v(i, 0) = W[1] * r[2] - W[2] * r[1];
        v(i, 1) = W[2] * r[0] - W[0] * r[2];
        v(i, 2) = W[0] * r[1] - W[1] * r[0];
        for (int d = 0; d < 3; ++d) w(i, d) = Im(i) > 0 ? W[d] : 0.0;
      });
}

// The relaxed parts' initial velocities must be the rotation's (or none): a part given another
// initial motion would silently lose it.
void checkInitialVelocity(Model& model, const IntView& free, const PreloadOptions& o,
                          const Params& where) {
  auto& N = model.nodes;
  auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), free);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
  const double W[3] = {o.omega * o.axis[0], o.omega * o.axis[1], o.omega * o.axis[2]};
  std::string bad;
  for (int i = 0; i < N.count && bad.empty(); ++i) {
    if (!hf(i)) continue;
    const double r[3] = {x(i, 0) - o.center[0], x(i, 1) - o.center[1], x(i, 2) - o.center[2]};
    const double u[3] = {W[1] * r[2] - W[2] * r[1], W[2] * r[0] - W[0] * r[2],
                         W[0] * r[1] - W[1] * r[0]};
    double still = 0, diff = 0, ref = 0;
    for (int d = 0; d < 3; ++d) {
      still += v(i, d) * v(i, d);
      diff += (v(i, d) - u[d]) * (v(i, d) - u[d]);
      ref += u[d] * u[d];
    }
    if (still > 0 && diff > 1e-12 * (ref + 1)) {
      std::ostringstream s;
      s << "part '" << model.partNames[size_t(part(i))]
        << "' is relaxed, but its initial velocity at node " << i << " (" << v(i, 0) << ", "
        << v(i, 1) << ", " << v(i, 2) << ") is not the pre-load's rotation (" << u[0] << ", "
        << u[1] << ", " << u[2]
        << "): give the part no initial motion, or the same rotation ('Initial Angular "
           "Velocity' = omega * 'Axis' about 'Rotation Center' = 'Center')";
      bad = s.str();
    }
  }
  bad = Comm::world().firstMessage(bad);
  if (!bad.empty()) where.fail(bad);
}

// What the relaxed state depends on besides the mesh and the rotation: the relaxed parts'
// input, their materials' and the FE section's.
std::string signature(const Model& model, const PreloadOptions& o) {
  std::string s;
  const Params parts = model.input.sublist("Parts"), mats = model.input.sublist("Materials");
  for (const auto& name : o.parts) {
    const Params p = parts.sublist(name);
    s += toXml(p);
    if (p.has("Material") && mats.hasSublist(p.string("Material")))
      s += toXml(mats.sublist(p.string("Material")));
  }
  return s + toXml(model.input.sublist("FE"));
}

void say(const std::string& s) {
  if (Comm::world().root()) std::printf("%s\n", s.c_str()), std::fflush(stdout);
}

// Dynamic relaxation (theory.md §4.5, eqs. (68)-(70)).
void relax(Model& model, Scheduler& scheduler, const IntView& free, const PreloadOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  scheduler.setPreloadLoad([&](Model& m) { centrifugal(m, free, o); });
  model.preload = true;
  model.t = TimeState{};
  scheduler.initialise(model);
  Vec3View fPrev("shrike::preload_f_prev", model.nodes.count);
  Kokkos::deep_copy(fPrev, model.nodes.f);
  double residual = 1, lastLog = 0, c = 0;
  long long step = 0, lastLogStep = 0;
  char line[320];
  std::snprintf(line, sizeof line,
                "preload: dynamic relaxation of %zu part(s) at %.6g rpm, tolerance %.3g, at most "
                "%lld steps",
                o.parts.size(), o.omega * 60000 / (2 * M_PI), o.tolerance, o.maxSteps);
  say(line);
  while (true) {
    scheduler.advanceVelocities(model);
    const Measures ms = measure(model, free, o, fPrev);
    ++step;
    residual = ms.load2 > 0 ? std::sqrt(ms.residual2 / ms.load2) : 0.0;
    // Critical damping of the slower of the two modes the Rayleigh quotients of the
    // displacement (Underwood's adaptive dynamic relaxation) and of the velocity see (eq. (69));
    // kept while neither is positive.
    {
      const double wu = ms.uKu > 0 && ms.uMu > 0 ? std::sqrt(ms.uKu / ms.uMu) : 0.0;
      const double wv = ms.vKv > 0 && ms.vMv > 0 ? std::sqrt(ms.vKv / ms.vMv) : 0.0;
      if (wu > 0 || wv > 0) c = 2 * (wu > 0 && wv > 0 ? std::min(wu, wv) : std::max(wu, wv));
    }
    damp(model, free, c);
    const bool done = residual <= o.tolerance;
    if (step % o.reportInterval == 0 || done) {
      const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      // The residual falls about geometrically: the steps left at the rate since the last line.
      std::string eta;
      if (!done && lastLog > residual && step > lastLogStep) {
        const double rate = std::log(lastLog / residual) / double(step - lastLogStep);
        const double left = std::log(residual / o.tolerance) / rate;
        char b[96];
        std::snprintf(b, sizeof b, ", about %.0f steps (%.0f s) left", left,
                      left * seconds / double(step));
        eta = b;
      }
      std::snprintf(line, sizeof line,
                    "preload: step %lld, residual %.3e (tolerance %.1e), kinetic energy %.3e J, "
                    "damping %.3g 1/ms, %.1f s%s",
                    step, residual, o.tolerance, ms.kinetic, c, seconds, eta.c_str());
      say(line);
      lastLog = residual, lastLogStep = step;
    }
    if (done) break;
    if (step >= o.maxSteps) {
      std::ostringstream s;
      s << "Shrike/Preload: the dynamic relaxation did not converge: after " << step
        << " steps the residual is " << residual << " > 'Tolerance' = " << o.tolerance
        << ". The impact stage was not started. Raise 'Max Steps' or "
           "'Tolerance', or check that every relaxed part is held (tied to a rigid part or by "
           "'Velocity' conditions)";
      throw RunError(s.str(), true);
    }
    scheduler.advancePositions(model);
  }
  model.preload = false;
  scheduler.setPreloadLoad(nullptr);
}

}  // namespace

void checkPreload(Model& model, const PreloadOptions& o, const Params& where) {
  if (!o.active()) return;
  std::error_code ec;
  if (!o.readState.empty() && !std::filesystem::is_regular_file(o.readState, ec))
    where.fail("'Read State' = '" + o.readState +
               "': no such file (write it with 'Write State' in a run that relaxes)");
  std::vector<int> ids;
  checkInitialVelocity(model, relaxedNodes(model, o, where, ids), o, where);
}

void runPreload(Model& model, Scheduler& scheduler, const PreloadOptions& o, const Params& where) {
  if (!o.active()) return;
  auto& N = model.nodes;
  std::vector<int> ids;
  const IntView free = relaxedNodes(model, o, where, ids);
  checkInitialVelocity(model, free, o, where);
  Vec3View v0("shrike::preload_v0", N.count), w0("shrike::preload_w0", N.count);
  Kokkos::deep_copy(v0, N.v);
  Kokkos::deep_copy(w0, N.w);
  if (!o.readState.empty()) {
    std::unique_ptr<StateReader> r;
    try {
      r = openCheckpoint(o.readState);
    } catch (const InputError& e) {
      where.fail(std::string("'Read State': ") + e.what());
    }
    // The relaxed parts and their materials (and the FE options) as when it was written: a
    // changed modulus or thickness would start the run from another structure's state.
    r->setScope("preload");
    if (!r->has("rotation"))
      r->fail("holds no pre-load state (it was not written by 'Write State')");
    if (r->text("signature") != signature(model, o))
      r->fail(
          "was relaxed for other relaxed parts, materials or 'FE' options than this "
          "input's (" +
          joinQuoted(o.parts) + "): relax again ('Write State')");
    r->setScope("");
    loadRelaxedState(
        *r, model, free, ids,
        {o.omega, o.axis[0], o.axis[1], o.axis[2], o.center[0], o.center[1], o.center[2]});
    say("preload: relaxed state read from " + o.readState);
  } else {
    // Relaxation starts from rest in the rotating frame.
    Kokkos::deep_copy(N.v, 0.0);
    Kokkos::deep_copy(N.w, 0.0);
    relax(model, scheduler, free, o);
  }
  // The impact stage starts at t = 0 from the relaxed state.
  model.t = TimeState{};
  startRotation(model, free, o, v0, w0);
  for (const auto& c : scheduler.components()) c->afterPreload(model);
  if (!o.writeState.empty()) {
    const std::string tmp = o.writeState + ".tmp";
    {
      CheckpointFile f(tmp);
      StateWriter& w = f.writer();
      w.text("input", toXml(model.input));
      w.text("input file", model.inputFile);
      saveModelState(w, model);
      w.setScope("preload");
      w.text("signature", signature(model, o));
      w.values("rotation",
               {o.omega, o.axis[0], o.axis[1], o.axis[2], o.center[0], o.center[1], o.center[2]});
      w.setScope("");
      f.finish();
    }
    commitCheckpoint(tmp, o.writeState);
    say("preload: relaxed state written to " + o.writeState);
  }
}

}  // namespace shrike
