// Contact (theory.md §5): VERIFICATION.md case 10, an SPH sphere on a free elastic hex8 plate
// and on a fixed rigid plate.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

struct Record {
  double worstMomentum = 0, worstEnergy = 0, maxPenetration = 0, finalVz = 0, maxActive = 0;
  double hourglassShare = 0;
  double worstNodalSum = 0, peakForce = 0;  // |sum of CONTACT_FORCE - interface force|, max |F|
  double finalContactEnergy = 0;
};

// The mean velocity along the unit vector `dir` of part `part` (its particles, or with `fe`
// its counted nodes), over all ranks.
double meanVelocity(Model& model, int part, bool fe, const std::array<double, 3>& dir = {1, 0, 0}) {
  std::vector<double> s = {0, 0};
  auto add = [&](const auto& vs, const auto& m, int i) {
    s[0] += m(i) * (vs(i, 0) * dir[0] + vs(i, 1) * dir[1] + vs(i, 2) * dir[2]), s[1] += m(i);
  };
  if (!fe) {
    const auto& P = model.particles;
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    auto pp = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
    for (int i = 0; i < P.numOwned; ++i)
      if (pp(i) == part) add(vs, m, i);
  } else {
    const auto& N = model.nodes;
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.vs);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
    auto pp = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    for (int i = 0; i < N.count; ++i)
      if (counted(i) && pp(i) == part) add(vs, m, i);
  }
  Comm::world().sumAll(s);
  return s[0] / s[1];
}

// The mass-weighted mean velocity of a part, all three components.
std::array<double, 3> meanVelocityVector(Model& model, int part, bool fe) {
  std::array<double, 3> v{};
  for (int d = 0; d < 3; ++d) {
    std::array<double, 3> e{};
    e[size_t(d)] = 1;
    v[size_t(d)] = meanVelocity(model, part, fe, e);
  }
  return v;
}

// Runs `input` (a path) step by step and records the checks. `iface` names the contact interface's
// history columns; `masterPart` (empty: every node) the nodes whose CONTACT_FORCE must sum to
// the interface's force; `fePart` (empty: the SPH particles) the part whose mean vertical
// velocity is reported at the end.
Record runCase(const std::string& input, const std::string& scratch,
               const std::string& iface = "impact", const std::string& masterPart = "",
               const std::string& fePart = "") {
  const ScratchDirectory dir(scratch);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const GlobalSums s0 = sim.sums();
  const double p0 = std::sqrt(s0.momentum[0] * s0.momentum[0] + s0.momentum[1] * s0.momentum[1] +
                              s0.momentum[2] * s0.momentum[2]);
  const double end = model.input.sublist("Time").real("End Time");
  const std::string col = "contact_" + iface + "_";
  const int master = masterPart.empty() ? -1 : model.partId(masterPart);
  Record r;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    for (int d = 0; d < 3; ++d)
      r.worstMomentum =
          std::max(r.worstMomentum, std::fabs(s.momentum[size_t(d)] - s0.momentum[size_t(d)]) / p0);
    r.worstEnergy = std::max(r.worstEnergy, std::fabs(s.total() - s0.total()) / s0.total());
    r.maxPenetration = std::max(r.maxPenetration, historyColumn(s, col + "max_penetration"));
    r.maxActive = std::max(r.maxActive, historyColumn(s, col + "active"));
    r.hourglassShare = s.hourglass / s0.total();
    // The per-node contact force (the CONTACT_FORCE output) sums to the interface's force. The
    // output's rule: the counted copy of every node (each copy, of a rigid body's node too,
    // holds the whole contact force: Model::addNodeLoads).
    const auto& N = model.nodes;
    auto fc = Kokkos::create_mirror_view_and_copy(HostSpace(), N.fc);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
    std::vector<double> sum = {0, 0, 0};
    for (int i = 0; i < N.count; ++i)
      if (counted(i) && (master < 0 || part(i) == master))
        for (int d = 0; d < 3; ++d) sum[size_t(d)] += fc(i, d);
    Comm::world().sumAll(sum);
    const char* c[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) {
      const double F = historyColumn(s, col + "force_" + c[d]);
      r.peakForce = std::max(r.peakForce, std::fabs(F));
      r.worstNodalSum = std::max(r.worstNodalSum, std::fabs(sum[size_t(d)] - F));
    }
    r.finalContactEnergy = s.contact;
  }
  // Mean vertical velocity of the sphere (or of the FE part) at the end.
  std::vector<double> s = {0, 0};
  if (fePart.empty()) {
    const auto& P = model.particles;
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    for (int i = 0; i < P.numOwned; ++i) s[0] += m(i) * vs(i, 2), s[1] += m(i);
  } else {
    const auto& N = model.nodes;
    const int fe = model.partId(fePart);
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.vs);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
    for (int i = 0; i < N.count; ++i)
      if (counted(i) && part(i) == fe) s[0] += m(i) * vs(i, 2), s[1] += m(i);
  }
  Comm::world().sumAll(s);
  r.finalVz = s[0] / s[1];
  return r;
}

}  // namespace

// Free elastic plate, no supports: momentum of the whole system to 1e-9, total energy (with
// the contact energy) within 1 %, penetration under the contact thickness (0.5 mm here).
TEST(ContactSphere, OnFreeElasticPlate) {
  const Record r = runCase(inputFile("contact_sphere.xml"), "contact-sphere");
  if (Comm::world().root())
    std::printf(
        "[ ContactSphere ] elastic plate: momentum drift %.2e, energy drift %.3f %%, "
        "largest penetration %.2e mm, up to %.0f contacts, hourglass %.1f %% of the "
        "energy, sphere vz at the end %.3f mm/ms\n",
        r.worstMomentum, 100 * r.worstEnergy, r.maxPenetration, r.maxActive, 100 * r.hourglassShare,
        r.finalVz);
  EXPECT_GT(r.maxActive, 0) << "the sphere never touched the plate";
  EXPECT_LT(r.worstNodalSum, 1e-9 * r.peakForce) << "CONTACT_FORCE does not sum to the force";
  EXPECT_LT(r.worstMomentum, 1e-9);
  EXPECT_LT(r.worstEnergy, 0.01);
  EXPECT_LT(r.maxPenetration, 0.5);
}

// Fixed rigid plate: the elastic sphere rebounds; energy within 1 %; penetration bounded.
TEST(ContactSphere, OnRigidPlate) {
  const Record r =
      runCase(inputFile("contact_sphere_rigid.xml"), "contact-sphere-rigid", "impact", "plate");
  if (Comm::world().root())
    std::printf(
        "[ ContactSphere ] rigid plate: energy drift %.3f %%, largest penetration %.2e mm, "
        "up to %.0f contacts, sphere vz at the end %.3f mm/ms (impact at -20)\n",
        100 * r.worstEnergy, r.maxPenetration, r.maxActive, r.finalVz);
  EXPECT_GT(r.maxActive, 0);
  EXPECT_LT(r.worstNodalSum, 1e-9 * r.peakForce) << "CONTACT_FORCE does not sum to the force";
  EXPECT_LT(r.worstEnergy, 0.01);
  EXPECT_LT(r.maxPenetration, 0.5);
  EXPECT_GT(r.finalVz, 10.0) << "an elastic sphere must rebound";
}

// Contact damping (theory.md eq. 52a) at half of critical, the sphere on the rigid plate: once
// the sphere has left the plate the undamped contact energy is back to about zero (the spring
// gave back what it took: the step's exact work, theory.md eq. 54), the damped one holds the
// work the damping took (positive, many times more), the rebound is slower, and the total
// energy with the contact energy stays within 1 %.
TEST(ContactSphere, DampingDissipatesIntoContactEnergy) {
  const ScratchDirectory dir("contact-damping");
  const Record undamped =
      runCase(inputFile("contact_sphere_rigid.xml"), "contact-undamped", "impact", "plate");
  const std::string master =
      "<Parameter name=\"Master Parts\" type=\"Array(string)\" value=\"{plate}\"/>";
  const std::string input = editedInput(
      dir, "damped.xml", inputFile("contact_sphere_rigid.xml"),
      {{master, master + "<Parameter name=\"Damping\" type=\"double\" value=\"0.5\"/>"}});
  const Record r = runCase(input, "contact-damped", "impact", "plate");
  if (Comm::world().root())
    std::printf(
        "[ ContactSphere ] damping 0.5: rebound vz %.3f mm/ms (undamped %.3f), contact "
        "energy at the end %.4e J (undamped %.4e), energy drift %.3f %% (undamped %.3f %%)\n",
        r.finalVz, undamped.finalVz, r.finalContactEnergy, undamped.finalContactEnergy,
        100 * r.worstEnergy, 100 * undamped.worstEnergy);
  EXPECT_GT(r.maxActive, 0);
  EXPECT_GT(r.finalVz, 0.0) << "the sphere still leaves the plate";
  EXPECT_LT(r.finalVz, undamped.finalVz) << "the damping took no energy from the rebound";
  EXPECT_GT(r.finalContactEnergy, 10 * std::fabs(undamped.finalContactEnergy));
  EXPECT_LT(r.worstEnergy, 0.01);
}

// The pressure probe (theory.md eq. 57): a disc holding the whole contact patch measures the
// interface's normal force over its area at every step, and its peak column is the running
// maximum of those values.
TEST(ContactSphere, PressureProbe) {
  const ScratchDirectory dir("contact-probe");
  Simulation sim(inputFile("contact_probe.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  const double area = M_PI * 20.0 * 20.0;
  double worst = 0, peakForce = 0, runningMax = 0, worstPeak = 0;
  int touching = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    const double fz = historyColumn(s, "contact_impact_force_z");  // the plate's normal is +z
    const double probe = historyColumn(s, "contact_impact_probe_pressure");
    worst = std::max(worst, std::fabs(probe * area - std::fabs(fz)));
    peakForce = std::max(peakForce, std::fabs(fz));
    runningMax = std::max(runningMax, probe);
    worstPeak =
        std::max(worstPeak, std::fabs(historyColumn(s, "contact_impact_probe_peak") - runningMax));
    touching += fz != 0;
  }
  if (Comm::world().root())
    std::printf(
        "[ ContactSphere ] probe: |p A - |F_z|| <= %.2e kN (peak force %.3f kN, %d steps "
        "in contact), peak %.4f GPa\n",
        worst, peakForce, touching, runningMax);
  EXPECT_GT(touching, 10);
  EXPECT_LT(worst, 1e-12 * peakForce);
  EXPECT_EQ(worstPeak, 0.0);
}

namespace {
// The bird's mass, and its impulse, mean force over the steady phase [0.2, 0.8] L/u0 and peak
// contact pressure on the plate, integrated step by step over the run of `input`.
struct Wilbeck {
  double mass = 0, impulse = 0, steady = 0, peak = 0;
};
Wilbeck wilbeckRun(const std::string& input, const std::string& scratch) {
  const ScratchDirectory dir(scratch);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  const double u0 = 116, L = 222.4, T = L / u0;
  Wilbeck w;
  w.mass = sim.sums().mass;
  double fPrev = 0, tPrev = 0, steady = 0, steadyTime = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    const double f = historyColumn(s, "contact_strike_force_x"), t = model.t.time;
    w.impulse += 0.5 * (f + fPrev) * (t - tPrev);
    if (t > 0.2 * T && t < 0.8 * T)
      steady += 0.5 * (f + fPrev) * (t - tPrev), steadyTime += t - tPrev;
    w.peak = std::max(w.peak, historyColumn(s, "contact_strike_max_pressure"));
    fPrev = f, tPrev = t;
  }
  w.steady = steady / steadyTime;
  return w;
}
constexpr double kRho0 = 1e-6, kU0 = 116, kD = 111.2, kUs = 1782;
const double kArea = M_PI * kD * kD / 4;
}  // namespace

// The bird on a rigid plate against Wilbeck's theory (VERIFICATION.md): impulse m u0 within 3 %,
// mean force over the steady phase rho0 A u0^2 within 15 %; the peak contact pressure is
// reported against P_H (its convergence with resolution is in docs/verification.md).
TEST(WilbeckBird, ImpulseAndSteadyForce) {
  const Wilbeck w = wilbeckRun(inputFile("../bird_plate_coarse.xml"), "wilbeck");
  if (Comm::world().root())
    std::printf(
        "[ WilbeckBird ] mass %.4f kg; impulse %.2f kN ms vs m u0 = %.2f (%+.2f %%); mean "
        "force over [0.2, 0.8] L/u0 %.1f kN vs rho0 A u0^2 = %.1f (%+.1f %%); peak contact "
        "pressure %.4f GPa vs P_H = %.4f (%.0f %%)\n",
        w.mass, w.impulse, w.mass * kU0, 100 * (w.impulse / (w.mass * kU0) - 1), w.steady,
        kRho0 * kArea * kU0 * kU0, 100 * (w.steady / (kRho0 * kArea * kU0 * kU0) - 1), w.peak,
        kRho0 * kUs * kU0, 100 * w.peak / (kRho0 * kUs * kU0));
  EXPECT_NEAR(w.impulse / (w.mass * kU0), 1.0, 0.03);
  EXPECT_NEAR(w.steady / (kRho0 * kArea * kU0 * kU0), 1.0, 0.15);
}

// The same bird meshed as hex8 elements (input/meshes/bird_hex_coarse.xml, 8 mm, 5,488
// elements) and turned into one particle per element at set-up (input/bird_plate_hex.xml,
// Generate = 'Hex Block', issue 20 part 1). Its impulse per m u0 must lie within the lattice
// bird's resolution study (input/bird_plate_coarse.xml at 8, 5.5 and 4 mm, 2026-12-24, each
// integrated step by step as here: +0.11, -0.67, -0.90 % of m u0; docs/verification.md) and
// its steady force within Wilbeck's 15 %, as the lattice bird's. (Against the study's steady
// forces, -11.0, -10.6, -10.1 % of rho0 A u0^2, it lies 1.8 points above: docs/verification.md.)
TEST(WilbeckBird, HexMeshedBirdAsParticles) {
  const Wilbeck w = wilbeckRun(inputFile("../bird_plate_hex.xml"), "wilbeck-hex");
  const double impulse = w.impulse / (w.mass * kU0) - 1;
  if (Comm::world().root())
    std::printf(
        "[ WilbeckBird ] hex8 bird as particles: mass %.4f kg; impulse %.2f kN ms, %+.2f %% of "
        "m u0 (the lattice study -0.90 ... +0.11 %%); steady force %.1f kN, %+.1f %% of rho0 A "
        "u0^2 (the lattice study -11.0 ... -10.1 %%)\n",
        w.mass, w.impulse, 100 * impulse, w.steady,
        100 * (w.steady / (kRho0 * kArea * kU0 * kU0) - 1));
  EXPECT_GE(impulse, -0.0090);
  EXPECT_LE(impulse, 0.0011);
  EXPECT_NEAR(w.steady / (kRho0 * kArea * kU0 * kU0), 1.0, 0.15);
}

// Robustness (issue 6): water spheres at 200 m/s on a rigid cube's corner, an edge and the node
// where four faces meet, and one at 1,000 m/s on a rigid plate 1 mm thick, with a search only
// every 50 steps (input/verification/contact_robustness.xml). At every step no particle is deeper
// inside the cube than half its element (2.5 mm) or inside the plate deeper than half its
// thickness (0.5 mm: deeper points belong to the far face, which would push them through), none
// has passed through the plate, none is inside either at the end, and each sphere was turned:
// its mean velocity along its approach fell below 60 % of the impact speed (the junction's and
// the fast one's stop or rebound; at the corner and the edge the water flows on along the faces,
// which keeps about 45 %).
TEST(ContactRobustness, NoLeakAtCornersEdgesJunctionsNorThroughAThinPlate) {
  const ScratchDirectory dir("contact-robustness");
  Simulation sim(inputFile("contact_robustness.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const std::vector<std::string> parts = {"corner", "edge", "junction", "fast"};
  const double s3 = 1 / std::sqrt(3.0), s2 = 1 / std::sqrt(2.0);
  const std::array<std::array<double, 3>, 4> dir3 = {
      {{-s3, -s3, -s3}, {s2, 0, -s2}, {0, 0, 1}, {1, 0, 0}}};
  const std::array<double, 4> speed = {200, 200, 200, 1000};
  std::vector<int> id;
  for (const auto& n : parts) id.push_back(model.partId(n));
  // Depth inside the cube [-5, 5]^3 and the plate [20, 21] x [-5, 5]^2 (positive inside).
  auto depths = [](double x, double y, double z) {
    const double cube = std::min({5 - std::fabs(x), 5 - std::fabs(y), 5 - std::fabs(z)});
    const double plate = std::min({x - 20, 21 - x, 5 - std::fabs(y), 5 - std::fabs(z)});
    return std::array<double, 2>{cube, plate};
  };
  double cubeDepth = -1e300, plateDepth = -1e300, endDepth = -1e300;
  double through = 0;
  std::vector<double> along(4, 0.0);
  stepToEnd(sim, [&](Model&) {
    const auto& P = model.particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    std::vector<double> w = {-1e300, -1e300, 0, -1e300};  // cube, plate, through, now
    for (int i = 0; i < P.numOwned; ++i) {
      const auto dd = depths(x(i, 0), x(i, 1), x(i, 2));
      w[0] = std::max(w[0], dd[0]), w[1] = std::max(w[1], dd[1]),
      w[3] = std::max({w[3], dd[0], dd[1]});
      if (x(i, 0) > 21 && std::fabs(x(i, 1)) < 5 && std::fabs(x(i, 2)) < 5) w[2] += 1;
    }
    std::vector<double> mx = {w[0], w[1], w[3]};
    Comm::world().maxAll(mx);
    std::vector<double> n = {w[2]};
    Comm::world().sumAll(n);
    cubeDepth = std::max(cubeDepth, mx[0]), plateDepth = std::max(plateDepth, mx[1]);
    endDepth = mx[2], through += n[0];  // endDepth: the last step's
  });
  for (size_t k = 0; k < 4; ++k) along[k] = meanVelocity(model, id[k], false, dir3[k]);
  if (Comm::world().root())
    std::printf(
        "[ ContactRobustness ] deepest inside the cube %.3f mm, in the plate %.3f mm "
        "(negative: outside); particles through the plate %.0f; deepest at the end %.3f mm; "
        "velocity along the approach at the end: corner %.1f, edge %.1f, junction %.1f, fast "
        "%.1f mm/ms\n",
        cubeDepth, plateDepth, through, endDepth, along[0], along[1], along[2], along[3]);
  EXPECT_LT(cubeDepth, 2.5);
  EXPECT_LT(plateDepth, 0.5);
  EXPECT_EQ(through, 0.0);
  EXPECT_LT(endDepth, 0.0);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_LT(along[k], 0.6 * speed[k]) << parts[k] << " was not turned";
}

namespace {
// Per step: time, the interface's force along x and its probe pressure; and the particle count.
struct BirdHistory {
  std::vector<double> t, fx, probe;
  long long particles = 0;
};
BirdHistory birdHistory(const std::string& input, const std::string& scratch) {
  const ScratchDirectory dir(scratch);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  BirdHistory h;
  h.particles = sim.sums().particles;
  stepToEnd(sim, [&](Model& model) {
    const GlobalSums s = sim.sums();
    h.t.push_back(model.t.time);
    h.fx.push_back(historyColumn(s, "contact_strike_force_x"));
    h.probe.push_back(historyColumn(s, "contact_strike_probe_pressure"));
  });
  return h;
}
}  // namespace

// The quarter model of input/bird_plate_quarter.xml (particles clipped to y, z >= 0, symmetry
// planes y = 0 and z = 0, a quarter plate, a quarter probe disc: `Probe Fraction` 0.25) is the
// whole bird: at the 8 mm lattice and the whole bird's position, over its first 0.1 ms (the nose
// spread to r = 60 mm over the plate), 4 x its force and its probe pressure on the disc of radius
// D/4 equal the whole bird's at every step to round-off, with a quarter of the particles.
TEST(WilbeckBird, QuarterModelIsTheWholeBird) {
  const ScratchDirectory dir("wilbeck-quarter");
  const std::string probe =
      "<Parameter name=\"Probe Radius\" type=\"double\" value=\"27.8\"/>"
      "<Parameter name=\"Probe Center\" type=\"Array(double)\" value=\"{0, 0, 0}\"/>";
  const std::string master =
      "<Parameter name=\"Master Parts\" type=\"Array(string)\" value=\"{plate}\"/>";
  const std::string end = "<Parameter name=\"End Time\" type=\"double\" value=\"0.1\"/>";
  const std::string src = std::string(SHRIKE_SOURCE_DIR) + "/input/";
  const std::string whole =
      editedInput(dir, "whole.xml", src + "bird_plate_coarse.xml",
                  {{master, master + probe},
                   {"<Parameter name=\"End Time\" type=\"double\" value=\"2.6\"/>", end}});
  const std::string quarter =
      editedInput(dir, "quarter.xml", src + "bird_plate_quarter.xml",
                  {{"<Parameter name=\"Spacing\" type=\"double\" value=\"2\"/>",
                    "<Parameter name=\"Spacing\" type=\"double\" value=\"8\"/>"},
                   {"value=\"{-113.2, 0, 0}\"", "value=\"{-117, 0, 0}\""},
                   {"<Parameter name=\"Probe Radius\" type=\"double\" value=\"3.6\"/>",
                    "<Parameter name=\"Probe Radius\" type=\"double\" value=\"27.8\"/>"},
                   {"<Parameter name=\"End Time\" type=\"double\" value=\"0.06\"/>", end}});
  const BirdHistory a = birdHistory(whole, "wilbeck-whole-run"),
                    b = birdHistory(quarter, "wilbeck-quarter-run");
  ASSERT_EQ(a.t.size(), b.t.size());
  ASSERT_GT(a.t.size(), 10u);
  double peakF = 0, peakP = 0, worstF = 0, worstP = 0, worstT = 0;
  for (size_t k = 0; k < a.t.size(); ++k) {
    peakF = std::max(peakF, std::fabs(a.fx[k]));
    peakP = std::max(peakP, a.probe[k]);
    worstF = std::max(worstF, std::fabs(4 * b.fx[k] - a.fx[k]));
    worstP = std::max(worstP, std::fabs(b.probe[k] - a.probe[k]));
    worstT = std::max(worstT, std::fabs(b.t[k] - a.t[k]));
  }
  if (Comm::world().root())
    std::printf(
        "[ WilbeckBird ] quarter model: %lld of %lld particles; over %zu steps |4 F_q - F| "
        "<= %.2e of the peak %.2f kN, |p_q - p| <= %.2e of the peak probe %.4f GPa\n",
        b.particles, a.particles, a.t.size(), worstF / peakF, peakF, worstP / peakP, peakP);
  EXPECT_EQ(4 * b.particles, a.particles);
  EXPECT_GT(peakF, 10.0) << "the bird never struck the plate";
  EXPECT_LT(worstT, 1e-12);
  EXPECT_LT(worstF, 1e-9 * peakF);
  EXPECT_LT(worstP, 1e-9 * peakP);
}

namespace {
// One particle against a rounded edge (theory.md eq. (50a)), run to the end: the drift of the
// total energy (with the contact energy) and the contact energy left at the end, relative to the
// initial energy, the largest number of contacts, and the final velocity.
struct EdgeBounce {
  double energyDrift = 0, contactLeft = 0, maxActive = 0;
  double deepestMet = 0;  // the most negative gap in the particles' contact history (eq. (52b))
  std::array<double, 3> v{};
};
EdgeBounce bounceOffEdge(const std::string& input, const std::string& scratch,
                         const std::string& iface = "edge") {
  const ScratchDirectory dir(scratch);
  Simulation sim(inputFile(input), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  const GlobalSums s0 = sim.sums();
  EdgeBounce b;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    b.maxActive = std::max(b.maxActive, historyColumn(s, "contact_" + iface + "_active"));
    auto gap = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.contactGap);
    std::vector<double> deepest = {0};
    for (int i = 0; i < model.particles.numOwned; ++i) deepest[0] = std::max(deepest[0], -gap(i));
    model.maxAll(deepest);
    b.deepestMet = std::min(b.deepestMet, -deepest[0]);
  }
  const GlobalSums s = sim.sums();
  b.energyDrift = std::fabs(s.total() - s0.total()) / s0.total();
  b.contactLeft = std::fabs(s.contact) / s0.total();
  b.v = meanVelocityVector(model, model.partId("ball"), false);
  return b;
}
}  // namespace

// Rounded edges (theory.md eq. (50a)): a particle (r = 0.5 mm) at 20 m/s along the bisector of a
// fixed rigid block's convex edge, and in the plane of a rigid shell plate straight at its free
// edge, meets only the edge; the undamped penalty spring gives its energy back, so it leaves at
// its speed, straight back (reference: the elastic rebound off a round obstacle hit centrally,
// speed and direction kept). Tolerances: the speed within 1 % and the contact energy left
// within 1 % of the initial energy (a penalty spring integrated over ten steps returns the
// energy to O(omega dt): measured 0.25-0.35 % and 0.49 %), 0.1 m/s across the direction, the
// balance (the step's exact work, theory.md eq. (54)) to 1e-9. Without the rounding the
// particle meets the faces only inside their 2 % extension, 0.01 mm from the edge, already
// 0.49 mm (block) or 1 mm (shell) deep, and is thrown off with the spring's energy.
TEST(ContactEdges, ParticleBouncesOffRoundedEdges) {
  struct Case {
    const char* input;
    std::array<double, 3> out;  // the expected direction of the rebound
  };
  const double c = std::sqrt(0.5);
  for (const Case& k :
       {Case{"contact_edge.xml", {c, 0, c}}, Case{"contact_shell_edge.xml", {1, 0, 0}}}) {
    const EdgeBounce b = bounceOffEdge(k.input, "contact-edge");
    const double along = b.v[0] * k.out[0] + b.v[1] * k.out[1] + b.v[2] * k.out[2];
    double across2 = 0;
    for (int d = 0; d < 3; ++d) across2 += std::pow(b.v[size_t(d)] - along * k.out[size_t(d)], 2);
    if (Comm::world().root())
      std::printf(
          "[ ContactEdges ] %s: energy drift %.2e, contact energy left %.2e, up to %.0f "
          "contact(s), leaves at %.4f m/s along the expected direction, %.2e m/s across "
          "it (arrived at 20)\n",
          k.input, b.energyDrift, b.contactLeft, b.maxActive, along, std::sqrt(across2));
    EXPECT_GT(b.maxActive, 0) << k.input << ": it never touched";
    EXPECT_LT(b.energyDrift, 1e-9) << k.input;
    EXPECT_LT(b.contactLeft, 0.01) << k.input;
    EXPECT_NEAR(along, 20.0, 0.2) << k.input;
    EXPECT_LT(std::sqrt(across2), 0.1) << k.input;
  }
}

// Contact history (theory.md eq. (52b)): a particle inside a rigid block's middle element column,
// met by the end face it is already 0.75 mm behind (three times its contact thickness) when it
// enters that face's candidate list, leaves through it at its speed (reference: no force, since the
// penetration was not made by an approach; tolerance 1e-9 of the speed, no contact energy left).
// Without the history the spring's stored energy throws it back.
TEST(ContactEdges, FaceMetFromBehindGivesNoKick) {
  const EdgeBounce b = bounceOffEdge("contact_inside.xml", "contact-inside", "inside");
  if (Comm::world().root())
    std::printf(
        "[ ContactEdges ] contact_inside.xml: met %.3f mm deep, up to %.0f contact(s) "
        "with a force, leaves at (%.9f, %.2e, %.2e) m/s (moved at 20 along x), contact "
        "energy left %.2e, energy drift %.2e\n",
        -b.deepestMet, b.maxActive, b.v[0], b.v[1], b.v[2], b.contactLeft, b.energyDrift);
  EXPECT_LT(b.deepestMet, -0.5) << "the end face never met it deep";
  EXPECT_NEAR(b.v[0], 20.0, 20e-9);
  EXPECT_LT(std::fabs(b.v[1]) + std::fabs(b.v[2]), 1e-9);
  EXPECT_LT(b.contactLeft, 1e-9);
  EXPECT_LT(b.energyDrift, 1e-9);
}

// The same for FE nodes ('Nodes to Surface', contact_inside_nodes.xml): a free one-element hex8
// block inside the rigid block's middle column, its nodes met by the end face 5 mm behind it,
// leaves at its speed (reference: no force; tolerances as above, the energy balance to 1e-9).
// Without the history the spring throws the nodes back and the element is torn apart.
TEST(ContactNodes, FaceMetFromBehindGivesNoKick) {
  const ScratchDirectory dir("contact-inside-nodes");
  Simulation sim(inputFile("contact_inside_nodes.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const GlobalSums s0 = sim.sums();
  double maxActive = 0, xFront = -1e9;
  stepToEnd(sim, [&](Model&) {
    maxActive = std::max(maxActive, historyColumn(sim.sums(), "contact_inside_active"));
  });
  const GlobalSums s = sim.sums();
  const int ball = model.partId("ball");
  const std::array<double, 3> v = meanVelocityVector(model, ball, true);
  {
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    auto pp = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.part);
    double lo = 1e9;
    for (int i = 0; i < model.nodes.count; ++i)
      if (pp(i) == ball) lo = std::min(lo, x(i, 0));
    xFront = Comm::world().minAll(lo);
  }
  const double drift = std::fabs(s.total() - s0.total()) / s0.total();
  const double left = std::fabs(s.contact) / s0.total();
  if (Comm::world().root())
    std::printf(
        "[ ContactNodes ] contact_inside_nodes.xml: up to %.0f contact(s) with a force, the "
        "block's "
        "last node at x = %.3f mm (past the end face at 0), leaves at (%.9f, %.2e, %.2e) m/s "
        "(moved at 20 along x), contact energy left %.2e, energy drift %.2e\n",
        maxActive, xFront, v[0], v[1], v[2], left, drift);
  EXPECT_GT(xFront, 0.0) << "the block never went through the end face";
  EXPECT_NEAR(v[0], 20.0, 20e-9);
  EXPECT_LT(std::fabs(v[1]) + std::fabs(v[2]), 1e-9);
  EXPECT_LT(left, 1e-9);
  EXPECT_LT(drift, 1e-9);
}

namespace {
// A block sliding on a held shell plate under gravity with mu = 0.3: the slope of its velocity
// over [1, 14] ms (the deceleration) and its velocity at the end.
std::array<double, 2> slide(const std::string& input, const std::string& scratch, bool fe) {
  const ScratchDirectory dir(scratch);
  Simulation sim(inputFile(input), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  const int block = model.partId("block");
  double st = 0, sv = 0, stt = 0, stv = 0, n = 0, vEnd = 1;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const double v = meanVelocity(model, block, fe), t = model.t.time;
    if (t > 1 && t < 14) st += t, sv += v, stt += t * t, stv += t * v, n += 1;
    vEnd = v;
  }
  return {(n * stv - st * sv) / (n * stt - st * st), vEnd};
}
}  // namespace

// Coulomb friction: a particle block sliding on a held shell plate under gravity decelerates at
// mu g and stops (VERIFICATION plan of issue 6).
TEST(ContactFriction, SlidingBlockDeceleratesAtMuG) {
  const double mu = 0.3, g = 0.01, v0 = 0.05, end = 20;
  const auto [slope, vEnd] = slide("friction_slide.xml", "friction", false);
  if (Comm::world().root())
    std::printf(
        "[ ContactFriction ] deceleration %.4e mm/ms^2 vs mu g = %.4e (%+.2f %%); velocity "
        "at %.0f ms %.2e (stops at v0/(mu g) = %.1f ms)\n",
        -slope, mu * g, 100 * (-slope / (mu * g) - 1), end, vEnd, v0 / (mu * g));
  EXPECT_NEAR(-slope / (mu * g), 1.0, 0.05);
  EXPECT_LT(std::fabs(vEnd), 1e-3 * v0);
}

// The same with a hex8 block and 'Nodes to Surface' (friction between FE parts).
TEST(ContactNodes, SlidingHex8BlockDeceleratesAtMuG) {
  const double mu = 0.3, g = 0.01, v0 = 0.05, end = 20;
  const auto [slope, vEnd] = slide("friction_slide_fe.xml", "friction-fe", true);
  if (Comm::world().root())
    std::printf(
        "[ ContactNodes ] hex8 block sliding: deceleration %.4e mm/ms^2 vs mu g = %.4e "
        "(%+.2f %%); velocity at %.0f ms %.2e (stops at v0/(mu g) = %.1f ms)\n",
        -slope, mu * g, 100 * (-slope / (mu * g) - 1), end, vEnd, v0 / (mu * g));
  EXPECT_NEAR(-slope / (mu * g), 1.0, 0.05);
  EXPECT_LT(std::fabs(vEnd), 1e-3 * v0);
}

// --- FE-FE node-to-face contact (theory.md §5.4).

// A hex8 block onto a free elastic hex8 plate, symmetric: the momentum of the system to 1e-9,
// its energy (with the contact energy) within 1 %, penetration under 5 % of the plate's 1 mm
// element, and the plate's CONTACT_FORCE summing to the interface force.
TEST(ContactNodes, BlockOnFreeElasticPlate) {
  const Record r =
      runCase(inputFile("contact_fe_block.xml"), "contact-fe-block", "impact", "plate", "block");
  if (Comm::world().root())
    std::printf(
        "[ ContactNodes ] block on elastic plate: momentum drift %.2e, energy drift %.3f %%, "
        "largest penetration %.2e mm (elements 1 and 2 mm), up to %.0f contacts, hourglass %.2f %% "
        "of the energy, block vz at the end %.3f mm/ms (impact at -20)\n",
        r.worstMomentum, 100 * r.worstEnergy, r.maxPenetration, r.maxActive, 100 * r.hourglassShare,
        r.finalVz);
  EXPECT_GT(r.maxActive, 0) << "the block never touched the plate";
  EXPECT_LT(r.worstNodalSum, 1e-9 * r.peakForce) << "CONTACT_FORCE does not sum to the force";
  EXPECT_LT(r.worstMomentum, 1e-9);
  EXPECT_LT(r.worstEnergy, 0.01);
  EXPECT_LT(r.maxPenetration, 0.05 * 1.0);
  EXPECT_GT(r.finalVz, -20.0 * 0.9) << "the block did not slow down";
}

// The block onto a fixed rigid plate: it rebounds; energy within 1 %; penetration bounded.
TEST(ContactNodes, BlockOnRigidPlateRebounds) {
  const Record r =
      runCase(inputFile("contact_fe_rigid.xml"), "contact-fe-rigid", "impact", "plate", "block");
  if (Comm::world().root())
    std::printf(
        "[ ContactNodes ] block on rigid plate: energy drift %.3f %%, largest penetration "
        "%.2e mm, up to %.0f contacts, block vz at the end %.3f mm/ms (impact at -20)\n",
        100 * r.worstEnergy, r.maxPenetration, r.maxActive, r.finalVz);
  EXPECT_GT(r.maxActive, 0);
  EXPECT_LT(r.worstNodalSum, 1e-9 * r.peakForce) << "CONTACT_FORCE does not sum to the force";
  EXPECT_LT(r.worstEnergy, 0.01);
  EXPECT_LT(r.maxPenetration, 0.05 * 2.0);
  EXPECT_GT(r.finalVz, 10.0) << "an elastic block must rebound";
}

namespace {
// A hairpin of SHELL4 elements: a lower leg on z = 0 (x from L to 0), a half circle of radius R
// about (0, ., R) and an upper leg on z = 2R (x from 0 to L), nw elements across the width W.
// Node set "lower": the lower leg's nodes.
MeshData hairpin(double L, double R, double W, int nLeg, int nBend, int nw) {
  MeshData m;
  m.title = "hairpin";
  const int nk = 2 * nLeg + nBend + 1;
  NodeSetData lower;
  lower.id = 1, lower.name = "lower";
  for (int k = 0; k < nk; ++k) {
    double x, z;
    if (k <= nLeg) {
      x = L * (1 - double(k) / nLeg), z = 0;
    } else if (k < nLeg + nBend) {
      const double a = -M_PI / 2 - M_PI * double(k - nLeg) / nBend;
      x = R * std::cos(a), z = R + R * std::sin(a);
    } else {
      x = L * double(k - nLeg - nBend) / nLeg, z = 2 * R;
    }
    for (int j = 0; j <= nw; ++j) {
      m.x.push_back(x), m.y.push_back(W * (double(j) / nw - 0.5)), m.z.push_back(z);
      m.nodeIds.push_back((long long)m.x.size());
      if (k <= nLeg) lower.nodes.push_back(m.numNodes() - 1);
    }
  }
  MeshBlock b;
  b.id = 1, b.name = "strip", b.type = ElementType::Shell4;
  for (int k = 0; k + 1 < nk; ++k)
    for (int j = 0; j < nw; ++j) {
      const int a = k * (nw + 1) + j;
      for (int v : {a, a + nw + 1, a + nw + 2, a + 1}) b.connectivity.push_back(v);
      b.elementIds.push_back((long long)b.elementIds.size() + 1);
    }
  m.blocks.push_back(b);
  m.nodeSets.push_back(lower);
  return m;
}
}  // namespace

// Self-contact: a shell hairpin (thickness 1 mm, legs 6 mm apart) is closed by its own motion:
// the lower leg is held, the rest starts at 50 m/s towards it. Its upper leg lands on its lower
// leg: no node may pass through the strip's own faces (checked on the coordinates, not on the
// contact's own numbers) and the largest penetration stays a small fraction of the thickness.
TEST(ContactNodes, SelfContactOfAFoldedShellStrip) {
  const ScratchDirectory dir("contact-self");
  const double L = 30, R = 3, W = 10, t = 1;
  const int nLeg = 10, nBend = 8, nw = 3;
  writeScratchMesh(dir, "hairpin.e", hairpin(L, R, W, nLeg, nBend, nw));
  const std::string xml = R"XML(<ParameterList name="Shrike">
  <ParameterList name="Mesh"><Parameter name="File" type="string" value=")XML" +
                          std::string(dir) + R"XML(/hairpin.e"/></ParameterList>
  <ParameterList name="Materials"><ParameterList name="aluminium">
    <Parameter name="Type" type="string" value="Elastic"/>
    <Parameter name="Density" type="double" value="2.7e-6"/>
    <Parameter name="Young's Modulus" type="double" value="70"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
  </ParameterList></ParameterList>
  <ParameterList name="Parts"><ParameterList name="strip">
    <Parameter name="Type" type="string" value="Shell"/>
    <Parameter name="Material" type="string" value="aluminium"/>
    <Parameter name="Block" type="string" value="strip"/>
    <Parameter name="Thickness" type="double" value="1"/>
    <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -50}"/>
  </ParameterList></ParameterList>
  <ParameterList name="Boundary Conditions"><ParameterList name="hold">
    <Parameter name="Type" type="string" value="Velocity"/>
    <Parameter name="Set" type="string" value="lower"/>
  </ParameterList></ParameterList>
  <ParameterList name="Contacts"><ParameterList name="fold">
    <Parameter name="Type" type="string" value="Nodes to Surface"/>
    <Parameter name="Slave Parts" type="Array(string)" value="{strip}"/>
    <Parameter name="Self Contact" type="bool" value="true"/>
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="0.3"/></ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="double" value="0.05"/></ParameterList>
</ParameterList>
)XML";
  Simulation sim(writeScratchFile(dir, "self.xml", xml), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = 0.3;
  double maxPen = 0, maxActive = 0, lowest = 1e300;
  const auto& N = model.nodes;
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  // Upper-leg nodes (path index k > nLeg + nBend) over the lower leg (0 < x < L).
  const long long firstUpper = (long long)(nLeg + nBend + 1) * (nw + 1) + 1;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    maxPen = std::max(maxPen, historyColumn(s, "contact_fold_max_penetration"));
    maxActive = std::max(maxActive, historyColumn(s, "contact_fold_active"));
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
    std::vector<double> low = {-1e300};  // minus the lowest z
    for (int i = 0; i < N.count; ++i)
      if (gid(i) >= firstUpper && x(i, 0) > 0 && x(i, 0) < L) low[0] = std::max(low[0], -x(i, 2));
    model.maxAll(low);
    lowest = std::min(lowest, -low[0]);
  }
  if (Comm::world().root())
    std::printf(
        "[ ContactNodes ] self-contact of a folded shell strip (t = %.1f mm): up to %.0f "
        "contacts, largest penetration %.2e mm, lowest upper-leg node at z = %.3f mm "
        "(touching at %.1f)\n",
        t, maxActive, maxPen, lowest, t);
  EXPECT_GT(maxActive, 0) << "the strip never closed";
  EXPECT_LT(lowest, 1.5 * t) << "the upper leg did not reach the lower one";
  EXPECT_GT(lowest, 0.8 * t) << "a node went into (or through) the strip's own faces";
  EXPECT_LT(maxPen, 0.1 * t);
}
