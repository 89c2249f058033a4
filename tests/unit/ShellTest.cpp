// Belytschko-Lin-Tsay shells (theory.md §4.3): the element pieces, the membrane patch test,
// the cantilever frequency (VERIFICATION.md case 9 for shells), the energy of a vibrating
// plate and a J2 plate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "core/io/Exodus.hpp"
#include "modules/fem/Shell4.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

const char* kSteel = R"(<ParameterList name="Materials"><ParameterList name="steel">
    <Parameter name="Type" type="string" value="Elastic"/>
    <Parameter name="Density" type="double" value="7.85e-6"/>
    <Parameter name="Young's Modulus" type="double" value="210"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
  </ParameterList></ParameterList>)";

// Sums over the counted nodes of every rank.
template <class F>
std::vector<double> nodeSums(const Model& model, int n, F&& add) {
  const auto& N = model.nodes;
  std::vector<double> s(size_t(n), 0.0);
  auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
  for (int i = 0; i < N.count; ++i)
    if (counted(i)) add(i, s);
  Comm::world().sumAll(s);
  return s;
}

}  // namespace

// Gauss points integrate polynomials of degree 2n - 1 exactly; the plane-stress return lands
// on the yield surface with the hardening of the plastic increment, and a pure shear trial
// returns radially.
TEST(ShellElement, GaussPointsAndPlaneStressReturn) {
  for (int n = 1; n <= shell4::kMaxLayers; ++n) {
    const shell4::Layers L = shell4::gaussLayers(n);
    for (int deg = 0; deg <= 2 * n - 1; ++deg) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += L.weight[k] * std::pow(L.zeta[k], deg);
      const double exact = deg % 2 ? 0.0 : 1.0 / (deg + 1);  // (1/2) int_-1^1 z^deg
      EXPECT_NEAR(s, exact, 1e-14) << n << " points, degree " << deg;
    }
  }
  const double E = 210, nu = 0.3, G = E / (2 * (1 + nu)), sy0 = 0.3, H = 1.5;
  const double trials[4][3] = {{0.5, 0.0, 0.0}, {0.4, -0.3, 0.1}, {0.8, 0.7, 0.05}, {0, 0, 0.4}};
  for (const auto& t : trials) {
    double s[3] = {t[0], t[1], t[2]};
    const double ep = 0.01;
    const double dep = shell4::planeStressReturn(s, E, nu, sy0, H, ep);
    const double q = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * s[2] * s[2]);
    EXPECT_GT(dep, 0);
    EXPECT_NEAR(q, sy0 + H * (ep + dep), 1e-12);
    if (t[0] == 0 && t[1] == 0) {
      // Pure shear: tau = tau_trial - G * 3 dep / sqrt(3) (radial return, 3G dep on q).
      const double qt = std::sqrt(3.0) * t[2];
      EXPECT_NEAR(dep, (qt - sy0 - H * ep) / (3 * G + H), 1e-12);
      EXPECT_NEAR(s[0], 0, 1e-15);
    }
  }
  double s[3] = {0.1, 0.05, 0.02};  // inside the surface: untouched
  EXPECT_EQ(shell4::planeStressReturn(s, E, nu, sy0, H, 0), 0.0);
  EXPECT_EQ(s[0], 0.1);
}

// The membrane patch test (MacNeal & Harder's 5-element distorted patch) in a tilted plane: a
// linear in-plane velocity field gives every element the same strain rate and plane stress to
// round-off, the interior nodes feel no force and no node a moment.
TEST(ShellPatch, DistortedMembranePatchIsExact) {
  const ScratchDirectory dir("shell-patch");
  const double P2[8][2] = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  const int Q[5][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  // The plane: orthonormal p1, p2 (normal p3) through x0.
  const double r14 = std::sqrt(14.0);
  const auto R = rotation({1 / r14, 2 / r14, 3 / r14}, 0.7);
  double p[3][3];
  for (int i = 0; i < 3; ++i)
    for (int d = 0; d < 3; ++d) p[i][d] = R[size_t(d)][size_t(i)];  // columns of R
  const double x0[3] = {3, -2, 5}, scale = 100;
  MeshData mesh;
  for (const auto& q : P2) {
    double X[3];
    for (int d = 0; d < 3; ++d) X[d] = x0[d] + scale * (q[0] * p[0][d] + q[1] * p[1][d]);
    mesh.x.push_back(X[0]), mesh.y.push_back(X[1]), mesh.z.push_back(X[2]);
  }
  for (int i = 0; i < 8; ++i) mesh.nodeIds.push_back(i + 1);
  MeshBlock b;
  b.id = 1, b.name = "patch", b.type = ElementType::Shell4;
  for (const auto& q : Q)
    for (int a = 0; a < 4; ++a) b.connectivity.push_back(q[a]);
  for (int e = 0; e < 5; ++e) b.elementIds.push_back(e + 1);
  mesh.blocks.push_back(b);
  writeScratchMesh(dir, "patch.e", mesh);
  const std::string input =
      writeScratchFile(dir, "patch.xml", std::string(R"(<ParameterList name="Shrike">
  <ParameterList name="Mesh"><Parameter name="File" type="string" value="patch.e"/></ParameterList>
  )") + kSteel + R"(
  <ParameterList name="Parts"><ParameterList name="patch">
    <Parameter name="Type" type="string" value="Shell"/>
    <Parameter name="Material" type="string" value="steel"/>
    <Parameter name="Block" type="string" value="patch"/>
    <Parameter name="Thickness" type="double" value="0.5"/>
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="1"/></ParameterList>
</ParameterList>)");
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  // In-plane velocity gradient (with a spin part) in the plane's basis, v = L2 (u1, u2) in the
  // mid-step positions x - dt/2 v where the element takes its rates (theory.md §4.3): with u
  // at x, v = M u, M = (I + dt/2 L2)^-1 L2.
  const double L2[2][2] = {{1e-3, 4e-4}, {-2e-4, -6e-4}};
  const double dt = 1e-3;
  const double A2[2][2] = {{1 + 0.5 * dt * L2[0][0], 0.5 * dt * L2[0][1]},
                           {0.5 * dt * L2[1][0], 1 + 0.5 * dt * L2[1][1]}};
  const double det = A2[0][0] * A2[1][1] - A2[0][1] * A2[1][0];
  const double Ai[2][2] = {{A2[1][1] / det, -A2[0][1] / det}, {-A2[1][0] / det, A2[0][0] / det}};
  double M[2][2];
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) M[r][c] = Ai[r][0] * L2[0][c] + Ai[r][1] * L2[1][c];
  auto& N = model.nodes;
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  for (int i = 0; i < N.count; ++i) {
    double u[2] = {0, 0};
    for (int k = 0; k < 2; ++k)
      for (int d = 0; d < 3; ++d) u[k] += (hx(i, d) - x0[d]) * p[k][d];
    for (int d = 0; d < 3; ++d) {
      hv(i, d) = 0;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) hv(i, d) += p[r][d] * M[r][c] * u[c];
    }
  }
  Kokkos::deep_copy(N.v, hv);
  model.t.dtPrev = model.t.dt = dt;
  sim.scheduler().computeForces(model);
  // Reference: plane stress sigma = dt C d, d = sym(L2).
  const Material& mat = materials(model)[0];
  PlaneStressConstants pc;
  ASSERT_TRUE(mat.planeStress(pc));
  const double Cp = pc.E / (1 - pc.nu * pc.nu), G = pc.E / (2 * (1 + pc.nu));
  const double d11 = L2[0][0], d22 = L2[1][1], d12 = 0.5 * (L2[0][1] + L2[1][0]);
  const double ref[2][2] = {{dt * Cp * (d11 + pc.nu * d22), dt * 2 * G * d12},
                            {dt * 2 * G * d12, dt * Cp * (d22 + pc.nu * d11)}};
  double worst = 0, worstShear = 0;
  int elements = 0;
  for (const auto& E : model.elements) {
    auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
    auto pr = Kokkos::create_mirror_view_and_copy(HostSpace(), E.p);
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    const int per = E.pointsPerElement();
    ASSERT_EQ(per, 5);
    for (int el = 0; el < E.numElements(); ++el, ++elements) {
      double xe[4][3], e[3][3];
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d) xe[a][d] = hx(conn(el, a), d);
      ASSERT_TRUE(shell4::frame(xe, e));
      // Q_rk = p_r . e_k maps the element frame to the plane's basis.
      double Qm[2][2];
      for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 2; ++k)
          Qm[r][k] = p[r][0] * e[k][0] + p[r][1] * e[k][1] + p[r][2] * e[k][2];
      for (int k = 0; k < per; ++k) {
        const int i = el * per + k;
        const double sl[2][2] = {{S(i, 0) - pr(i), S(i, 3)}, {S(i, 3), S(i, 1) - pr(i)}};
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c) {
            double s = 0;
            for (int a = 0; a < 2; ++a)
              for (int bb = 0; bb < 2; ++bb) s += Qm[r][a] * sl[a][bb] * Qm[c][bb];
            worst = std::max(worst, std::fabs(s - ref[r][c]));
          }
        worstShear = std::max(
            {worstShear, std::fabs(S(i, 4)), std::fabs(S(i, 5)), std::fabs(S(i, 2) - pr(i))});
      }
    }
  }
  EXPECT_EQ(Comm::world().sumAll((long long)elements), 5);
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), N.f);
  auto mt = Kokkos::create_mirror_view_and_copy(HostSpace(), N.mt);
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  double fInterior = 0, fBoundary = 0, mMax = 0;
  for (int i = 0; i < N.count; ++i) {
    const double m = std::sqrt(f(i, 0) * f(i, 0) + f(i, 1) * f(i, 1) + f(i, 2) * f(i, 2));
    if (gid(i) > 4)
      fInterior = std::max(fInterior, m);
    else
      fBoundary = std::max(fBoundary, m);
    mMax =
        std::max(mMax, std::sqrt(mt(i, 0) * mt(i, 0) + mt(i, 1) * mt(i, 1) + mt(i, 2) * mt(i, 2)));
  }
  fInterior = Comm::world().maxAll(fInterior), fBoundary = Comm::world().maxAll(fBoundary);
  mMax = Comm::world().maxAll(mMax);
  worst = Comm::world().maxAll(worst), worstShear = Comm::world().maxAll(worstShear);
  const double sref = std::fabs(ref[0][0]);
  if (Comm::world().root())
    std::printf(
        "[ ShellPatch ] max |sigma - sigma_ref| %.2e (|sigma| ~ %.1e), transverse %.1e, "
        "interior force %.2e vs boundary %.2e, largest moment %.1e\n",
        worst, sref, worstShear, fInterior, fBoundary, mMax);
  EXPECT_LT(worst, 1e-12 * sref);
  EXPECT_LT(worstShear, 1e-12 * sref);
  EXPECT_GT(fBoundary, 0);
  EXPECT_LT(fInterior, 1e-11 * fBoundary);
  EXPECT_LT(mMax, 1e-11 * fBoundary * scale);
}

// VERIFICATION.md case 9 for shells: the first bending frequency of a clamped strip within
// 5 % of Euler-Bernoulli, from the zero crossings of the tip's transverse displacement.
TEST(ShellCantilever, FirstBendingFrequency) {
  const ScratchDirectory dir("shell-cantilever");
  Simulation sim(inputFile("shell_cantilever.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const Material& mat = materials(model)[0];
  PlaneStressConstants pc;
  ASSERT_TRUE(mat.planeStress(pc));
  const double rho0 = mat.density(), t = 2, Lb = 100;
  const double omega = 1.8751 * 1.8751 * std::sqrt(pc.E * t * t / 12 / (rho0 * std::pow(Lb, 4)));
  const double end = model.input.sublist("Time").real("End Time");
  std::vector<double> crossings;
  double uPrev = 0, tPrev = 0, E0 = sim.sums().total(), worstDrift = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x0);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    const auto s = nodeSums(model, 2, [&](int i, std::vector<double>& acc) {
      if (x0(i, 0) > Lb - 1e-9) acc[0] += x(i, 2) - x0(i, 2), acc[1] += 1;
    });
    const double u = s[0] / s[1];
    if (model.t.time > 0.2 && ((uPrev > 0 && u <= 0) || (uPrev < 0 && u >= 0)))
      crossings.push_back(tPrev + (model.t.time - tPrev) * uPrev / (uPrev - u));
    uPrev = u, tPrev = model.t.time;
    worstDrift = std::max(worstDrift, std::fabs(sim.sums().total() - E0) / E0);
  }
  ASSERT_GE(crossings.size(), 3u) << "the tip did not oscillate";
  const double period = 2 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double w = 2 * M_PI / period;
  if (Comm::world().root())
    std::printf(
        "[ ShellCantilever ] %zu crossings, omega1 %.4f rad/ms vs Euler-Bernoulli %.4f "
        "(%+.2f %%); energy drift %.3f %%\n",
        crossings.size(), w, omega, 100 * (w / omega - 1), 100 * worstDrift);
  EXPECT_NEAR(w / omega, 1.0, 0.05);
}

// A square plate clamped on one edge, started with a smooth bending-and-twisting velocity
// field (with the matching fibre rotations): the total energy (translational and rotational
// kinetic, internal, hourglass) stays within 0.5 %, the energy really moves between kinetic
// and internal, and the hourglass work stays under 5 % of the peak internal energy.
TEST(ShellEnergy, VibratingPlateConservesEnergy) {
  const ScratchDirectory dir("shell-energy");
  const std::string input =
      writeScratchFile(dir, "plate.xml", std::string(R"X(<ParameterList name="Shrike">
  )X") + kSteel + R"X(
  <ParameterList name="Parts"><ParameterList name="plate">
    <Parameter name="Type" type="string" value="Shell"/>
    <Parameter name="Material" type="string" value="steel"/>
    <Parameter name="Thickness" type="double" value="2"/>
    <Parameter name="Generate" type="string" value="Plate"/>
    <Parameter name="Edge U" type="Array(double)" value="{100, 0, 0}"/>
    <Parameter name="Edge V" type="Array(double)" value="{0, 100, 0}"/>
    <Parameter name="Cells U" type="int" value="10"/>
    <Parameter name="Cells V" type="int" value="10"/>
  </ParameterList></ParameterList>
  <ParameterList name="Boundary Conditions"><ParameterList name="clamp">
    <Parameter name="Type" type="string" value="Velocity"/>
    <Parameter name="Set" type="string" value="plate_u0"/>
    <Parameter name="RX" type="bool" value="true"/>
    <Parameter name="RY" type="bool" value="true"/>
    <Parameter name="RZ" type="bool" value="true"/>
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="12"/></ParameterList>
</ParameterList>)X");
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  auto& N = model.nodes;
  {
    // v_z = V (x/L)^2 (0.3 + y/L): zero on the clamped edge x = 0, bending plus twist, with
    // the fibre rotation rates of the Kirchhoff field: w_x = dv_z/dy, w_y = -dv_z/dx.
    auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), N.w);
    auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
    const double V = 0.5, L = 100;
    for (int i = 0; i < N.count; ++i) {
      const double u = hx(i, 0) / L, w = hx(i, 1) / L;
      hv(i, 2) = V * u * u * (0.3 + w);
      hw(i, 0) = V * u * u / L;
      hw(i, 1) = -2 * V * u * (0.3 + w) / L;
    }
    Kokkos::deep_copy(N.v, hv);
    Kokkos::deep_copy(N.vs, N.v);
    Kokkos::deep_copy(N.w, hw);
    Kokkos::deep_copy(N.ws, N.w);
  }
  const double end = model.input.sublist("Time").real("End Time");
  const GlobalSums g0 = sim.sums();
  const double E0 = g0.total();
  double worstDrift = 0, peakInternal = 1e-300, worstHg = 0, peakRot = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    const GlobalSums g = sim.sums();
    worstDrift = std::max(worstDrift, std::fabs(g.total() - E0) / E0);
    peakInternal = std::max(peakInternal, g.internal);
    worstHg = g.hourglass / peakInternal;  // cumulative work against the peak internal energy
    auto ws = Kokkos::create_mirror_view_and_copy(HostSpace(), N.ws);
    auto Im = Kokkos::create_mirror_view_and_copy(HostSpace(), N.Im);
    const auto r = nodeSums(model, 1, [&](int i, std::vector<double>& s) {
      s[0] += 0.5 * Im(i) * (ws(i, 0) * ws(i, 0) + ws(i, 1) * ws(i, 1) + ws(i, 2) * ws(i, 2));
    });
    peakRot = std::max(peakRot, r[0]);
  }
  if (Comm::world().root())
    std::printf(
        "[ ShellEnergy ] E0 %.6e over %lld steps: drift %.3f %%, peak internal %.1f %% of "
        "E0, hourglass/peak internal %.3f %%, peak rotational KE %.2e of E0\n",
        E0, model.t.step, 100 * worstDrift, 100 * peakInternal / E0, 100 * worstHg, peakRot / E0);
  EXPECT_GT(E0, 0);
  EXPECT_GT(peakInternal, 0.3 * E0);
  EXPECT_GT(peakRot, 0);
  EXPECT_LT(worstDrift, 0.005);
  EXPECT_LT(worstHg, 0.05);
}
