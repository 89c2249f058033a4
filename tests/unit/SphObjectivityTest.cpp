// VERIFICATION.md case 2: objectivity of the SPH stress update. A stressed elastic block in a
// rigid rotation through 90 degrees keeps its von Mises stress and its pressure, and its
// deviator turns with the body; a block in uniform translation develops no stress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/Comm.hpp"
#include "core/Component.hpp"
#include "core/Simulation.hpp"
#include "modules/materials/Material.hpp"
#include "modules/sph/SphSolver.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The initial state the tests impose: a general deviator (GPa) and a 0.1 % compression.
const std::array<double, 6> kS0 = {0.10, -0.04, -0.06, 0.03, -0.02, 0.05};
constexpr double kCompression = 1e-3;
// Rotation axis (unit, not a lattice axis, so every spin component is exercised) and the
// rotation: 90 degrees in 1000 steps of 1e-5 ms.
const std::array<double, 3> kAxis = {1.0 / 3, 2.0 / 3, 2.0 / 3};
constexpr int kSteps = 1000;
constexpr double kDt = 1e-5;
constexpr double kOmega = 0.5 * kPi / (kSteps * kDt);  // rad/ms

// Sets the imposed stress and density on this rank's particles and evaluates the EOS.
void imposeStress(Model& model) {
  auto& P = model.particles;
  auto S = Kokkos::create_mirror_view(P.S);
  auto rho = Kokkos::create_mirror_view(P.rho);
  Kokkos::deep_copy(rho, P.rho);
  for (int i = 0; i < P.numOwned; ++i) {
    for (int k = 0; k < 6; ++k) S(i, k) = kS0[size_t(k)];
    rho(i) *= 1 + kCompression;
  }
  Kokkos::deep_copy(P.S, S), Kokkos::deep_copy(P.rho, rho);
  const double dtPrev = model.t.dtPrev;
  model.t.dtPrev = 0;  // EOS only, no deviator increment
  sphSolver(model).updateMaterials(model);
  model.t.dtPrev = dtPrev;
}

// Where a particle is: the number of block faces (0 interior, 1 face, 2 edge, 3 corner) within
// its kernel support (2h = 2.4 dx), by reference position in the block [-5, 5]^2 x [-4, 4]
// (lattice sites at +-0.5 ... +-4.5, +-3.5).
int faces(double x, double y, double z) {
  return (std::fabs(x) > 4.5 - 2.4) + (std::fabs(y) > 4.5 - 2.4) + (std::fabs(z) > 3.5 - 2.4);
}
constexpr int kAll = -1;
const char* kRegion[4] = {"interior", "face", "edge", "corner"};

struct Errors {
  double vm = 0, p = 0, S = 0, rho = 0;  // relative, max over the particles checked
  int count = 0;
};

// Compares this rank's particles with the initial state turned by `turn`; reduced over the
// ranks.
Errors compare(const Model& model, double p0, double rho0,
               const std::array<std::array<double, 3>, 3>& turn, int region) {
  const auto& P = model.particles;
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
  const double vm0 = vonMises(kS0);
  const auto Sx = rotateVoigt(turn, kS0);
  Errors e;
  for (int i = 0; i < P.numOwned; ++i) {
    if (region != kAll && faces(x0(i, 0), x0(i, 1), x0(i, 2)) != region) continue;
    std::array<double, 6> s;
    for (int k = 0; k < 6; ++k) s[size_t(k)] = S(i, k);
    e.vm = std::max(e.vm, std::fabs(vonMises(s) - vm0) / vm0);
    e.p = std::max(e.p, std::fabs(p(i) - p0) / std::fabs(p0));
    e.rho = std::max(e.rho, std::fabs(rho(i) - rho0) / rho0);
    for (int k = 0; k < 6; ++k) e.S = std::max(e.S, std::fabs(s[size_t(k)] - Sx[size_t(k)]) / vm0);
    ++e.count;
  }
  const Comm& c = Comm::world();
  e.vm = c.maxAll(e.vm), e.p = c.maxAll(e.p), e.S = c.maxAll(e.S);
  e.rho = c.maxAll(e.rho);
  e.count = int(c.sumAll((long long)e.count));
  return e;
}

// Prints the errors of each region (interior, face, edge, corner particles) and returns the
// interior's.
Errors report(const char* what, const Model& model, double p0, double rho0,
              const std::array<std::array<double, 3>, 3>& turn) {
  Errors interior;
  for (int r = 0; r < 4; ++r) {
    const Errors e = compare(model, p0, rho0, turn, r);
    if (r == 0) interior = e;
    if (Comm::world().root())
      std::printf(
          "[ SphObjectivity ] %s, %-8s (%3d particles): |dvm|/vm %.2e, |dp|/p %.2e, "
          "|drho|/rho %.2e, |S - R S0 R^T|/vm %.2e\n",
          what, kRegion[r], e.count, e.vm, e.p, e.rho, e.S);
  }
  return interior;
}

}  // namespace

// The solver's phases driven directly, without the scheduler: at each step the particles are
// placed on the exactly rotated lattice x^{n+1} = R(omega t^{n+1}) x0 and given the half-step
// velocity of that motion, the chord (x^{n+1} - x^n) / dt; then the rates (velocity gradient
// and density rate, on the midpoint configuration) and the material update (Jaumann rate with
// the Hughes-Winget rotation). The phases run without the halo exchange, so the ghosts (copies
// of other ranks' particles, with their reference positions) are moved here too.
TEST(SphObjectivity, RigidRotationSolverPhases) {
  const ScratchDirectory dir("objectivity-phases");
  Simulation sim(inputFile("objectivity.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  SphSolver& solver = sphSolver(model);
  imposeStress(model);
  auto& P = model.particles;
  const double rho0 = materials(model)[0].density() * (1 + kCompression);
  const double p0 = materials(model)[0].bulkModulus() * kCompression;

  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
  auto x = Kokkos::create_mirror_view(P.x);
  auto v = Kokkos::create_mirror_view(P.v);
  const int all = P.size();  // owned and ghosts
  std::vector<double> prev(size_t(3 * all));
  for (int i = 0; i < all; ++i)
    for (int a = 0; a < 3; ++a) prev[size_t(3 * i + a)] = x0(i, a);  // block centred at 0
  for (int n = 1; n <= kSteps; ++n) {
    const auto R = rotation(kAxis, n * kOmega * kDt);
    for (int i = 0; i < all; ++i)
      for (int a = 0; a < 3; ++a) {
        x(i, a) =
            R[size_t(a)][0] * x0(i, 0) + R[size_t(a)][1] * x0(i, 1) + R[size_t(a)][2] * x0(i, 2);
        v(i, a) = (x(i, a) - prev[size_t(3 * i + a)]) / kDt;
        prev[size_t(3 * i + a)] = x(i, a);
      }
    Kokkos::deep_copy(P.x, x), Kokkos::deep_copy(P.v, v), Kokkos::deep_copy(P.vs, v);
    model.t.dtPrev = kDt;
    model.rebuild = true;
    solver.buildNeighbours(model);
    solver.computeRates(model);
    solver.updateMaterials(model);
  }
  const auto turn = rotation(kAxis, kSteps * kOmega * kDt);
  const Errors in = report("solver phases, 90 deg in 1000 steps", model, p0, rho0, turn);
  ASSERT_EQ(in.count, 4 * 4 * 2);
  EXPECT_LT(in.vm, 1e-6);
  EXPECT_LT(in.p, 1e-6);
  // The deviator turned with the body: S = R S0 R^T.
  EXPECT_LT(in.S, 1e-6);
}

namespace {
// Prescribes the rigid rotation on every owned particle in the Constraints phase: the
// half-step velocity is the chord of the exact rotation over the step, so the positions the
// scheduler integrates, x^{n+1} = x^n + dt v^{n+1/2}, lie on the rotated lattice to round-off.
class PrescribedRotation : public Component {
 public:
  std::string name() const override { return "test rotation"; }
  std::vector<Phase> phases() const override { return {Phase::Constraints}; }
  void run(Phase, Model& model) override {
    const double dt = model.t.dt;
    const auto R = rotation(kAxis, kOmega * dt);
    auto& P = model.particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto v = Kokkos::create_mirror_view(P.v);
    for (int i = 0; i < P.numOwned; ++i)
      for (int a = 0; a < 3; ++a) {
        double rx = -x(i, a);
        for (int b = 0; b < 3; ++b) rx += R[size_t(a)][size_t(b)] * x(i, b);
        v(i, a) = rx / dt;
      }
    Kokkos::deep_copy(P.v, v);
  }
};
}  // namespace

// The same rotation through the scheduler's time step (what a run does): positions by the
// central-difference update, halos and neighbour rebuilds by the scheduler, the rates from the
// half-step velocities.
TEST(SphObjectivity, RigidRotationTimeIntegration) {
  const ScratchDirectory dir("objectivity-steps");
  Simulation sim(inputFile("objectivity.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  sim.scheduler().add(std::make_shared<PrescribedRotation>());
  imposeStress(model);
  const double rho0 = materials(model)[0].density() * (1 + kCompression);
  const double p0 = materials(model)[0].bulkModulus() * kCompression;
  double t = 0;
  // The plot (docs/verification.md): von Mises stress and pressure during the rotation.
  const std::string plot = plotDataFile("case2_rotation.csv");
  const bool plotting = Comm::world().anyAll(!plot.empty());
  std::FILE* o = plot.empty() ? nullptr : std::fopen(plot.c_str(), "w");
  if (o) std::fprintf(o, "step,angle_deg,vm_min,vm_max,p_min,p_max,vm_err,p_err\n");
  for (int n = 0; n <= kSteps; ++n) {
    if (plotting && n % 10 == 0) {
      const auto& P = model.particles;
      auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
      auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
      double vlo = 1e300, vhi = -1e300, plo = 1e300, phi = -1e300;
      for (int i = 0; i < P.numOwned; ++i) {
        std::array<double, 6> s;
        for (int k = 0; k < 6; ++k) s[size_t(k)] = S(i, k);
        vlo = std::min(vlo, vonMises(s)), vhi = std::max(vhi, vonMises(s));
        plo = std::min(plo, p(i)), phi = std::max(phi, p(i));
      }
      const Comm& c = Comm::world();
      vlo = c.minAll(vlo), vhi = c.maxAll(vhi), plo = c.minAll(plo), phi = c.maxAll(phi);
      const Errors e = compare(model, p0, rho0, rotation(kAxis, kOmega * t), kAll);
      if (o)
        std::fprintf(o, "%d,%.9g,%.15g,%.15g,%.15g,%.15g,%.6e,%.6e\n", n, kOmega * t * 180 / kPi,
                     vlo, vhi, plo, phi, e.vm, e.p);
    }
    if (n == kSteps) break;
    ASSERT_DOUBLE_EQ(model.t.dt, kDt) << "the test needs a constant step";
    sim.scheduler().step(model);
    t += kDt;
  }
  if (o) std::fclose(o);
  const auto turn = rotation(kAxis, kOmega * t);
  const Errors in = report("time integration, 90 deg in 1000 steps", model, p0, rho0, turn);
  // The particles are on the rotated lattice.
  {
    const auto& P = model.particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
    double err = 0;
    for (int i = 0; i < P.numOwned; ++i)
      for (int a = 0; a < 3; ++a) {
        double y = 0;
        for (int b = 0; b < 3; ++b) y += turn[size_t(a)][size_t(b)] * x0(i, b);
        err = std::max(err, std::fabs(x(i, a) - y));
      }
    EXPECT_LT(Comm::world().maxAll(err), 1e-9);
  }
  ASSERT_EQ(in.count, 4 * 4 * 2);
  EXPECT_LT(in.vm, 1e-6);
  EXPECT_LT(in.p, 1e-6);
  EXPECT_LT(in.S, 1e-6);
}

// A block in uniform translation (a whole run, neighbour lists rebuilt as it moves) develops no
// stress: |S| and |p| stay below 1e-12 of the stress rho0 c |v| that stopping it would cause.
TEST(SphObjectivity, UniformTranslation) {
  const ScratchDirectory dir("objectivity-translation");
  Simulation sim(inputFile("translation.xml"), quietRun(dir));
  sim.setup();
  const long long steps = sim.run();
  Model& model = sim.model();
  const auto& P = model.particles;
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
  double smax = 0, pmax = 0, dv = 0;
  const double v0[3] = {30, -40, 120};
  for (int i = 0; i < P.numOwned; ++i) {
    for (int k = 0; k < 6; ++k) smax = std::max(smax, std::fabs(S(i, k)));
    pmax = std::max(pmax, std::fabs(p(i)));
    for (int a = 0; a < 3; ++a) dv = std::max(dv, std::fabs(v(i, a) - v0[a]));
  }
  const Comm& c = Comm::world();
  smax = c.maxAll(smax), pmax = c.maxAll(pmax), dv = c.maxAll(dv);
  const Material& mat = materials(model)[0];
  const double sref =
      mat.density() * mat.referenceWaveSpeed() * std::sqrt(30 * 30 + 40 * 40 + 120 * 120.0);
  if (c.root())
    std::printf(
        "[ SphObjectivity ] translation, %lld steps: max|S| %.3e, max|p| %.3e GPa "
        "(reference %.3f GPa), max|v - v0| %.3e mm/ms\n",
        steps, smax, pmax, sref, dv);
  EXPECT_GT(steps, 100);
  EXPECT_LT(smax, 1e-12 * sref);
  EXPECT_LT(pmax, 1e-12 * sref);
  EXPECT_LT(dv, 1e-9);
}
