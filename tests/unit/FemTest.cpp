// Finite elements (theory.md §4): the hex8 operator, the patch test (VERIFICATION.md case 7),
// the bar wave and energy (case 8), the cantilever frequency (case 9) and rigid bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "core/io/Exodus.hpp"
#include "modules/fem/Hex8.hpp"
#include "modules/fem/RigidBody.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

// B_a = int dN_a/dx dV by 2 x 2 x 2 Gauss points (exact for the trilinear element).
void gaussGradient(const double x[8], const double y[8], const double z[8], double b[8][3],
                   double& V) {
  const int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = 1 / std::sqrt(3.0);
  V = 0;
  for (int a = 0; a < 8; ++a) b[a][0] = b[a][1] = b[a][2] = 0;
  for (int q = 0; q < 8; ++q) {
    const double xi[3] = {g * s[q][0], g * s[q][1], g * s[q][2]};
    double dN[8][3], J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int a = 0; a < 8; ++a) {
      dN[a][0] = 0.125 * s[a][0] * (1 + s[a][1] * xi[1]) * (1 + s[a][2] * xi[2]);
      dN[a][1] = 0.125 * s[a][1] * (1 + s[a][0] * xi[0]) * (1 + s[a][2] * xi[2]);
      dN[a][2] = 0.125 * s[a][2] * (1 + s[a][0] * xi[0]) * (1 + s[a][1] * xi[1]);
      const double X[3] = {x[a], y[a], z[a]};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) J[i][k] += X[i] * dN[a][k];  // dX_i / dxi_k
    }
    double Ji[3][3];
    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                       J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                       J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        Ji[i][j] = (J[i1][j1] * J[i2][j2] - J[i1][j2] * J[i2][j1]) / det;  // (J^-1)_ij
      }
    V += det;
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) b[a][i] += dN[a][k] * Ji[k][i] * det;  // dN/dxi_k dxi_k/dx_i
  }
}

}  // namespace

// The closed-form volume gradient equals the Gauss-integrated mean gradient on distorted
// elements, and its volume the exact volume.
TEST(Hex8, VolumeGradientIsExact) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  const int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double x[8], y[8], z[8];
    for (int a = 0; a < 8; ++a)
      x[a] = 2 * s[a][0] + u(rng), y[a] = 1.5 * s[a][1] + u(rng), z[a] = s[a][2] + u(rng);
    double bx[8], by[8], bz[8], bg[8][3], Vg;
    const double V = hex8::volumeGradient(x, y, z, bx, by, bz);
    gaussGradient(x, y, z, bg, Vg);
    ASSERT_NEAR(V, Vg, 1e-12 * Vg);
    for (int a = 0; a < 8; ++a) {
      worst = std::max(worst, std::fabs(bx[a] - bg[a][0]));
      worst = std::max(worst, std::fabs(by[a] - bg[a][1]));
      worst = std::max(worst, std::fabs(bz[a] - bg[a][2]));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// VERIFICATION.md case 7: the MacNeal-Harder distorted patch of 7 hex8 in a unit cube under a
// linear velocity field: every element gets the same strain rate and stress to round-off, and
// the interior nodes feel no force.
TEST(FePatch, DistortedPatchIsExact) {
  const ScratchDirectory dir("fe-patch");
  // Outer cube corners, then the interior points of MacNeal & Harder (1985).
  const double P[16][3] = {{0, 0, 0},
                           {1, 0, 0},
                           {1, 1, 0},
                           {0, 1, 0},
                           {0, 0, 1},
                           {1, 0, 1},
                           {1, 1, 1},
                           {0, 1, 1},
                           {0.249, 0.342, 0.192},
                           {0.826, 0.288, 0.288},
                           {0.850, 0.649, 0.263},
                           {0.273, 0.750, 0.230},
                           {0.320, 0.186, 0.643},
                           {0.677, 0.305, 0.683},
                           {0.788, 0.693, 0.644},
                           {0.165, 0.745, 0.702}};
  // The inner hex and one hex between each of its faces and the cube's face.
  const int H[7][8] = {{8, 9, 10, 11, 12, 13, 14, 15}, {0, 1, 2, 3, 8, 9, 10, 11},  // z = 0 side
                       {12, 13, 14, 15, 4, 5, 6, 7},                                // z = 1 side
                       {0, 1, 9, 8, 4, 5, 13, 12},                                  // y = 0 side
                       {11, 10, 2, 3, 15, 14, 6, 7},                                // y = 1 side
                       {0, 8, 11, 3, 4, 12, 15, 7},                                 // x = 0 side
                       {9, 1, 2, 10, 13, 5, 6, 14}};                                // x = 1 side
  MeshData mesh;
  for (const auto& p : P) mesh.x.push_back(p[0]), mesh.y.push_back(p[1]), mesh.z.push_back(p[2]);
  for (int i = 0; i < 16; ++i) mesh.nodeIds.push_back(i + 1);
  MeshBlock b;
  b.id = 1, b.name = "patch", b.type = ElementType::Hex8;
  for (const auto& h : H)
    for (int a = 0; a < 8; ++a) b.connectivity.push_back(h[a]);
  for (int e = 0; e < 7; ++e) b.elementIds.push_back(e + 1);
  mesh.blocks.push_back(b);
  writeScratchMesh(dir, "patch.e", mesh);
  const std::string input = writeScratchFile(dir, "patch.xml", R"(<ParameterList name="Shrike">
  <ParameterList name="Mesh"><Parameter name="File" type="string" value="patch.e"/></ParameterList>
  <ParameterList name="Materials"><ParameterList name="m">
    <Parameter name="Type" type="string" value="Elastic"/>
    <Parameter name="Density" type="double" value="1e-6"/>
    <Parameter name="Young's Modulus" type="double" value="1"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.25"/>
  </ParameterList></ParameterList>
  <ParameterList name="Parts"><ParameterList name="patch">
    <Parameter name="Type" type="string" value="Solid"/>
    <Parameter name="Material" type="string" value="m"/>
    <Parameter name="Block" type="string" value="patch"/>
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="1"/></ParameterList>
</ParameterList>)");
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  // v = L x with a general (non-symmetric) L; one step of the rates, materials and forces.
  const double L[3][3] = {{1e-3, 2e-4, -3e-4}, {5e-4, -2e-3, 1e-4}, {-4e-4, 3e-4, 1.5e-3}};
  auto& N = model.nodes;
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  for (int i = 0; i < N.count; ++i)
    for (int r = 0; r < 3; ++r) {
      hv(i, r) = 0;
      for (int c = 0; c < 3; ++c) hv(i, r) += L[r][c] * hx(i, c);
    }
  Kokkos::deep_copy(N.v, hv);
  model.t.dtPrev = model.t.dt = 1e-3;
  sim.scheduler().computeForces(model);
  // The rates are taken at the mid-step geometry x_m = (I - dt/2 L) x, where the field reads
  // v = L (I - dt/2 L)^-1 x_m: that gradient is the exact reference.
  double Lm[3][3];
  {
    double A[3][3], Ai[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = (i == j) - 0.5e-3 * L[i][j];
    const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                       A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                       A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        Ai[i][j] = (A[i1][j1] * A[i2][j2] - A[i1][j2] * A[i2][j1]) / det;
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Lm[i][j] = 0;
        for (int k = 0; k < 3; ++k) Lm[i][j] += L[i][k] * Ai[k][j];
      }
  }
  const double Dref[6] = {Lm[0][0],
                          Lm[1][1],
                          Lm[2][2],
                          0.5 * (Lm[0][1] + Lm[1][0]),
                          0.5 * (Lm[1][2] + Lm[2][1]),
                          0.5 * (Lm[2][0] + Lm[0][2])};
  const double Wref[3] = {0.5 * (Lm[1][2] - Lm[2][1]), 0.5 * (Lm[2][0] - Lm[0][2]),
                          0.5 * (Lm[0][1] - Lm[1][0])};
  const Material& mat = materials(model)[0];
  const double G = mat.shearModulus(), dt = 1e-3, tr = (Dref[0] + Dref[1] + Dref[2]) / 3;
  double worstD = 0, worstS = 0;
  int elements = 0;
  for (const auto& E : model.elements) {
    auto D = Kokkos::create_mirror_view_and_copy(HostSpace(), E.D);
    auto W = Kokkos::create_mirror_view_and_copy(HostSpace(), E.W);
    auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
    for (int e = 0; e < E.numElements(); ++e, ++elements) {
      for (int k = 0; k < 6; ++k) worstD = std::max(worstD, std::fabs(D(e, k) - Dref[k]));
      for (int k = 0; k < 3; ++k) worstD = std::max(worstD, std::fabs(W(e, k) - Wref[k]));
      // The first stress increment of the rotated-zero deviator: 2 G dt dev(D).
      for (int k = 0; k < 6; ++k) {
        const double ref = 2 * G * dt * (Dref[k] - (k < 3 ? tr : 0.0));
        worstS = std::max(worstS, std::fabs(S(e, k) - ref));
      }
    }
  }
  EXPECT_EQ(Comm::world().sumAll((long long)elements), 7);
  // Interior nodes (ids 9-16): the assembled force vanishes against the boundary forces.
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), N.f);
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
  double fInterior = 0, fBoundary = 0, sum[3] = {0, 0, 0};
  for (int i = 0; i < N.count; ++i) {
    const double m = std::sqrt(f(i, 0) * f(i, 0) + f(i, 1) * f(i, 1) + f(i, 2) * f(i, 2));
    if (gid(i) > 8)
      fInterior = std::max(fInterior, m);
    else
      fBoundary = std::max(fBoundary, m);
    if (counted(i))
      for (int d = 0; d < 3; ++d) sum[d] += f(i, d);
  }
  fInterior = Comm::world().maxAll(fInterior), fBoundary = Comm::world().maxAll(fBoundary);
  std::vector<double> s(sum, sum + 3);
  Comm::world().sumAll(s);
  worstD = Comm::world().maxAll(worstD), worstS = Comm::world().maxAll(worstS);
  if (Comm::world().root())
    std::printf(
        "[ FePatch ] max |D - D_ref| %.2e (|D| ~ 2e-3), max |S - S_ref| %.2e, interior "
        "force %.2e vs boundary %.2e, sum of forces %.1e %.1e %.1e\n",
        worstD, worstS, fInterior, fBoundary, s[0], s[1], s[2]);
  EXPECT_LT(worstD, 1e-15);
  EXPECT_LT(worstS, 1e-17);  // S ~ 1e-6 GPa: relative 1e-11
  EXPECT_GT(fBoundary, 1e-8);
  EXPECT_LT(fInterior, 1e-11 * fBoundary);
  for (double c : s) EXPECT_LT(std::fabs(c), 1e-11 * fBoundary);
}

// VERIFICATION.md case 8: the front of the unloading wave runs at sqrt(E/rho) within 2 %; over
// 10 transits the total energy drifts less than 0.5 % and the hourglass energy stays under 5 %
// of the (peak) internal energy. The input runs at CFL 0.5: the sudden hold is an impulsive
// start, and the first step's energy error grows with dt (+0.45 % at 0.5, +1.45 % at 0.9).
TEST(FeBar, WaveSpeedAndEnergy) {
  const ScratchDirectory dir("fe-bar");
  Simulation sim(inputFile("fe_bar.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const Material& mat = materials(model)[0];
  const double K = mat.bulkModulus(), G = mat.shearModulus(), rho0 = mat.density();
  const double c0 = std::sqrt(9 * K * G / (3 * K + G) / rho0);
  const double V = 1.0, end = model.input.sublist("Time").real("End Time");
  std::vector<double> xs = {20, 30, 40, 50, 60, 70, 80};
  const size_t ns = xs.size();
  std::vector<double> arrival(ns, -1), previous(ns, V);
  const double E0 = sim.sums().total();
  double worstDrift = 0, worstHg = 0, tPrev = 0, peakInternal = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const auto& N = model.nodes;
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.vs);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    std::vector<double> sum(2 * ns, 0.0);
    for (int i = 0; i < N.count; ++i)
      for (size_t s = 0; s < ns; ++s)
        if (counted(i) && std::fabs(x0(i, 0) - xs[s]) < 0.1) sum[s] += vs(i, 0), sum[ns + s] += 1;
    Comm::world().sumAll(sum);
    for (size_t s = 0; s < ns; ++s) {
      const double u = sum[s] / sum[ns + s];
      if (arrival[s] < 0 && u <= 0.5 * V)
        arrival[s] = tPrev + (model.t.time - tPrev) * (previous[s] - 0.5 * V) / (previous[s] - u);
      previous[s] = u;
    }
    tPrev = model.t.time;
    const GlobalSums g = sim.sums();
    worstDrift = std::max(worstDrift, std::fabs(g.total() - E0) / E0);
    // Hourglass work is cumulative while the internal energy swings between 0 and E as the
    // wave runs: compare it with the internal energy's peak so far.
    peakInternal = std::max(peakInternal, g.internal);
    worstHg = std::max(worstHg, g.hourglass / peakInternal);
  }
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (size_t s = 0; s < ns; ++s) {
    ASSERT_GE(arrival[s], 0) << "no front at x = " << xs[s];
    st += arrival[s], sx += xs[s], stt += arrival[s] * arrival[s], stx += arrival[s] * xs[s];
  }
  const double c = (double(ns) * stx - st * sx) / (double(ns) * stt - st * st);
  if (Comm::world().root())
    std::printf(
        "[ FeBar ] front %.1f mm/ms vs sqrt(E/rho) %.1f (%+.2f %%); energy drift %.3f %% "
        "over 10 transits; hourglass/internal %.3f %%\n",
        c, c0, 100 * (c / c0 - 1), 100 * worstDrift, 100 * worstHg);
  EXPECT_NEAR(c / c0, 1.0, 0.02);
  EXPECT_LT(worstDrift, 0.005);
  EXPECT_LT(worstHg, 0.05);
}

// VERIFICATION.md case 9: first bending frequency of a hex8 cantilever within 5 % of
// Euler-Bernoulli, from the zero crossings of the tip's transverse displacement.
TEST(FeCantilever, FirstBendingFrequency) {
  const ScratchDirectory dir("fe-cantilever");
  Simulation sim(inputFile("fe_cantilever.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const Material& mat = materials(model)[0];
  const double K = mat.bulkModulus(), G = mat.shearModulus(), rho0 = mat.density();
  const double E = 9 * K * G / (3 * K + G), h = 10, Lb = 100;
  const double omega = 1.8751 * 1.8751 * std::sqrt(E * h * h / 12 / (rho0 * std::pow(Lb, 4)));
  const double end = model.input.sublist("Time").real("End Time");
  std::vector<double> crossings;
  double uPrev = 0, tPrev = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    const auto& N = model.nodes;
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    std::vector<double> s(2, 0.0);
    for (int i = 0; i < N.count; ++i)
      if (counted(i) && x0(i, 0) > Lb - 1e-9) s[0] += x(i, 2) - x0(i, 2), s[1] += 1;
    Comm::world().sumAll(s);
    const double u = s[0] / s[1];
    if (model.t.time > 0.05 && uPrev > 0 && u <= 0)
      crossings.push_back(tPrev + (model.t.time - tPrev) * uPrev / (uPrev - u));
    if (model.t.time > 0.05 && uPrev < 0 && u >= 0)
      crossings.push_back(tPrev + (model.t.time - tPrev) * uPrev / (uPrev - u));
    uPrev = u, tPrev = model.t.time;
  }
  ASSERT_GE(crossings.size(), 3u) << "the tip did not oscillate";
  // Half periods between successive crossings; the crossings are at k pi / omega1.
  const double period = 2 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double w = 2 * M_PI / period;
  if (Comm::world().root())
    std::printf(
        "[ FeCantilever ] %zu crossings, omega1 %.4f rad/ms vs Euler-Bernoulli %.4f (%+.2f %%)\n",
        crossings.size(), w, omega, 100 * (w / omega - 1));
  EXPECT_NEAR(w / omega, 1.0, 0.05);
}

// A free rigid body spinning about a non-principal axis keeps its kinetic energy and angular
// momentum (no torque).
TEST(RigidBody, FreeSpinConservesEnergyAndMomentum) {
  const ScratchDirectory dir("rigid-spin");
  Simulation sim(inputFile("rigid_spin.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const GlobalSums s0 = sim.sums();
  const double L0[3] = {historyColumn(s0, "rigid_brick_L_x"), historyColumn(s0, "rigid_brick_L_y"),
                        historyColumn(s0, "rigid_brick_L_z")};
  const double end = model.input.sublist("Time").real("End Time");
  double worstE = 0, worstL = 0;
  const double Lmag = std::sqrt(L0[0] * L0[0] + L0[1] * L0[1] + L0[2] * L0[2]);
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    worstE = std::max(worstE, std::fabs(s.kinetic - s0.kinetic) / s0.kinetic);
    for (int d = 0; d < 3; ++d)
      worstL = std::max(
          worstL,
          std::fabs(historyColumn(s, std::string("rigid_brick_L_") + "xyz"[d]) - L0[d]) / Lmag);
  }
  // The body did tumble: its orientation is far from a rotation about the initial axis.
  if (Comm::world().root())
    std::printf("[ RigidBody ] KE %.6e, drift %.2e; |L| %.6e, drift %.2e over %lld steps\n",
                s0.kinetic, worstE, Lmag, worstL, model.t.step);
  EXPECT_GT(s0.kinetic, 0);
  EXPECT_LT(worstL, 1e-12);
  EXPECT_LT(worstE, 1e-4);
}

// A free rigid body under a constant force (gravity) moves as F = m a: its centre follows the
// parabola exactly (the central difference is exact for a constant acceleration) and the
// resultant is m g.
TEST(RigidBody, ConstantForceGivesUniformAcceleration) {
  const ScratchDirectory dir("rigid-force");
  Simulation sim(inputFile("rigid_force.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  sim.run();
  const RigidBodies* rb = &rigidBodies(model);
  ASSERT_EQ(rb->bodies().size(), 1u);
  const RigidBodyState& b = rb->bodies()[0];
  const double m = 2.7e-6 * 30 * 20 * 10;
  const double t = model.t.time;
  ASSERT_NEAR(t, end, 1e-12);
  const double ref[3] = {15 + 1 * t, 10, 5 + 2 * t - 0.5 * t * t};
  double worst = 0;
  for (int d = 0; d < 3; ++d) worst = std::max(worst, std::fabs(b.com[size_t(d)] - ref[d]));
  if (Comm::world().root())
    std::printf(
        "[ RigidBody ] mass %.6e (exact %.6e); centre at t = %.2f: (%.12f, %.12f, %.12f), "
        "error %.2e; force z %.6e (m g = %.6e)\n",
        b.mass, m, t, b.com[0], b.com[1], b.com[2], worst, b.force[2], -m);
  EXPECT_NEAR(b.mass, m, 1e-12 * m);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(b.force[2], -m, 1e-9 * m);
  EXPECT_NEAR(b.force[0], 0, 1e-12 * m);
}

// A free rigid body with held directions (theory.md eq. (48b); LS-DYNA *MAT_RIGID CON1, CON2):
// a rigid shell plate tilted 30 degrees about x (so that its inertia couples z with y) spins
// about z at 1 rad/ms and slides along x at 1 mm/ms under gravity along -z, with Z held and the
// rotations about X and Y held. Every node must follow the exact motion x = (t, 0, 0) +
// Rz(t) X (the central difference is exact for it); free, the plate would fall and tumble.
namespace {
std::string heldPlate(const std::string& rigidBody, const std::string& velocity) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  char edges[256];
  std::snprintf(edges, sizeof edges,
                "<Parameter name=\"Origin\" type=\"Array(double)\" value=\"{-20, %.17g, %.17g}\"/>"
                "<Parameter name=\"Edge V\" type=\"Array(double)\" value=\"{0, %.17g, %.17g}\"/>",
                -10 * c, -10 * s, 20 * c, 20 * s);
  return std::string(
             "<ParameterList name=\"Shrike\"><ParameterList name=\"Materials\">"
             "<ParameterList name=\"rigid\"><Parameter name=\"Type\" type=\"string\" "
             "value=\"Rigid\"/><Parameter name=\"Density\" type=\"double\" value=\"7.85e-6\"/>"
             "</ParameterList></ParameterList><ParameterList name=\"Parts\">"
             "<ParameterList name=\"plate\"><Parameter name=\"Type\" type=\"string\" "
             "value=\"Shell\"/><Parameter name=\"Material\" type=\"string\" value=\"rigid\"/>"
             "<Parameter name=\"Generate\" type=\"string\" value=\"Plate\"/>") +
         edges +
         "<Parameter name=\"Edge U\" type=\"Array(double)\" value=\"{40, 0, 0}\"/>"
         "<Parameter name=\"Cells U\" type=\"int\" value=\"8\"/>"
         "<Parameter name=\"Cells V\" type=\"int\" value=\"4\"/>"
         "<Parameter name=\"Thickness\" type=\"double\" value=\"1\"/>"
         "<Parameter name=\"Initial Velocity\" type=\"Array(double)\" value=\"" +
         velocity +
         "\"/><Parameter name=\"Initial Angular Velocity\" type=\"Array(double)\" "
         "value=\"{0, 0, 1}\"/><ParameterList name=\"Rigid Body\">"
         "<Parameter name=\"Motion\" type=\"string\" value=\"Free\"/>" +
         rigidBody +
         "</ParameterList></ParameterList></ParameterList>"
         "<ParameterList name=\"Boundary Conditions\"><ParameterList name=\"gravity\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"Gravity\"/>"
         "<Parameter name=\"Acceleration\" type=\"Array(double)\" value=\"{0, 0, -1}\"/>"
         "</ParameterList></ParameterList><ParameterList name=\"Time\">"
         "<Parameter name=\"End Time\" type=\"double\" value=\"2\"/>"
         "<Parameter name=\"Max Time Step\" type=\"double\" value=\"0.01\"/>"
         "</ParameterList></ParameterList>";
}
const std::string kHeld =
    "<Parameter name=\"Constrained Translations\" type=\"Array(string)\" value=\"{Z}\"/>"
    "<Parameter name=\"Constrained Rotations\" type=\"Array(string)\" value=\"{X, Y}\"/>";
}  // namespace

TEST(RigidBody, HeldDirectionsStayAtRest) {
  const ScratchDirectory dir("rigid-held");
  Simulation sim(writeScratchFile(dir, "in.xml", heldPlate(kHeld, "{1, 0, 0}")), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const auto& N = model.nodes;
  const auto X = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
  const double end = model.input.sublist("Time").real("End Time");
  double worst = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    const auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
    const double t = model.t.time, c = std::cos(t), s = std::sin(t);
    for (int i = 0; i < N.count; ++i) {
      const double ex[3] = {t + c * X(i, 0) - s * X(i, 1), s * X(i, 0) + c * X(i, 1), X(i, 2)};
      for (int d = 0; d < 3; ++d) worst = std::max(worst, std::fabs(x(i, d) - ex[d]));
    }
  }
  const RigidBodyState& b = rigidBodies(model).bodies()[0];
  if (Comm::world().root())
    std::printf(
        "[ RigidBody ] held Z and rotations about X, Y: largest node error %.2e mm over "
        "%lld steps (t = %.2f); the force along z %.6e (m g = %.6e)\n",
        worst, model.t.step, model.t.time, b.force[2], -b.mass);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(b.force[2], -b.mass, 1e-9 * b.mass);  // gravity acts; the reaction holds it

  // Bad input: a held direction the body starts moving along or turning about, a held axis
  // named wrong or twice.
  auto error = [&](const std::string& tag, const std::string& rb, const std::string& v) {
    return setupError(writeScratchFile(std::string(dir) + "/" + tag, "in.xml", heldPlate(rb, v)),
                      std::string(dir) + "/" + tag);
  };
  std::string e = error("moving", kHeld, "{1, 0, 2}");
  EXPECT_NE(e.find("the centre of mass starts with the velocity 2.000000 mm/ms along Z"),
            std::string::npos)
      << e;
  e = error("turning",
            "<Parameter name=\"Constrained Rotations\" type=\"Array(string)\" value=\"{Z}\"/>",
            "{1, 0, 0}");
  EXPECT_NE(e.find("'Initial Angular Velocity' turns the body about Z, but 'Rigid "
                   "Body'/'Constrained Rotations' holds Z"),
            std::string::npos)
      << e;
  e = error("name",
            "<Parameter name=\"Constrained Rotations\" type=\"Array(string)\" value=\"{X, W}\"/>",
            "{1, 0, 0}");
  EXPECT_NE(e.find("'Constrained Rotations' holds 'W': the global axes are 'X', 'Y', 'Z'"),
            std::string::npos)
      << e;
  e = error("twice",
            "<Parameter name=\"Constrained Translations\" type=\"Array(string)\" "
            "value=\"{Z, Z}\"/>",
            "{1, 0, 0}");
  EXPECT_NE(e.find("'Constrained Translations' names 'Z' twice"), std::string::npos) << e;
}

// Element erosion by plastic strain (issue 5): eroded elements carry no stress, stop
// contributing and are marked; the others stay below the erosion strain.
// Over all ranks, per element with its `points` material points (1 for hex8, the layers for a
// shell): {eroded, eroded but with stress or no point at `strain`, active with a point at it}.
static std::vector<double> erosionCounts(const Model& model, double strain, int points) {
  std::vector<double> counts = {0, 0, 0};
  for (const auto& E : model.elements) {
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
    auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
    auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), E.p);
    EXPECT_EQ(int(ep.extent(0)), points * E.numElements()) << "points per element";
    for (int e = 0; e < E.numElements(); ++e) {
      double s2 = 0, epMax = 0;
      for (int k = 0; k < points; ++k) {
        const int i = e * points + k;
        s2 += p(i) * p(i);
        for (int q = 0; q < 6; ++q) s2 += S(i, q) * S(i, q);
        epMax = std::max(epMax, ep(i));
      }
      if (st(e) != 0) {
        counts[0] += 1;
        if (s2 > 0 || epMax < strain) counts[1] += 1;
      } else if (epMax >= strain) {
        counts[2] += 1;
      }
    }
  }
  Comm::world().sumAll(counts);
  return counts;
}

TEST(FeErosion, ElementsErodeAtThePlasticStrain) {
  const ScratchDirectory dir("fe-erosion");
  Simulation sim(inputFile("fe_erosion.xml"), quietRun(dir));
  sim.setup();
  sim.run();
  const std::vector<double> counts = erosionCounts(sim.model(), 0.05, 1);
  if (Comm::world().root())
    std::printf(
        "[ FeErosion ] %.0f of 80 elements eroded; eroded with stress or below 0.05: %.0f; "
        "active at or above 0.05: %.0f\n",
        counts[0], counts[1], counts[2]);
  EXPECT_GT(counts[0], 0);
  EXPECT_LT(counts[0], 80);
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[2], 0);
}

// Shells erode when one layer reaches the erosion strain (LS-DYNA's NUMFIP = 1): a J2 strip
// (20 x 2 SHELL4, 3 layers) pulled apart. Eroded elements carry no stress in any layer and have
// a layer at or above the strain; no active element has one.
TEST(FeErosion, ShellElementsErodeWhenALayerReachesThePlasticStrain) {
  const ScratchDirectory dir("fe-erosion-shell");
  Simulation sim(inputFile("fe_erosion_shell.xml"), quietRun(dir));
  sim.setup();
  sim.run();
  const std::vector<double> counts = erosionCounts(sim.model(), 0.05, 3);
  if (Comm::world().root())
    std::printf(
        "[ FeErosion ] shells: %.0f of 40 eroded; eroded with stress or below 0.05: %.0f; "
        "active at or above 0.05: %.0f\n",
        counts[0], counts[1], counts[2]);
  EXPECT_GT(counts[0], 0);
  EXPECT_LT(counts[0], 40);
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[2], 0);
}

// A rigid shell with a prescribed rotation (ramped): its nodes sit at the exact rotation.
TEST(RigidBody, PrescribedShellRotationIsExact) {
  const ScratchDirectory dir("rigid-shell");
  Simulation sim(inputFile("rigid_shell_spin.xml"), quietRun(dir));
  sim.setup();
  sim.run();
  Model& model = sim.model();
  const double t = model.t.time, T = 0.5, w = 9549.2965855137202 * 2 * M_PI / 60000;
  const double theta = t < T ? 0.5 * w * t * t / T : w * (t - 0.5 * T);
  const auto& N = model.nodes;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
  double worst = 0;
  for (int i = 0; i < N.count; ++i) {
    const double rx = x0(i, 0) - 10, ry = x0(i, 1);
    const double ex = 10 + std::cos(theta) * rx - std::sin(theta) * ry;
    const double ey = std::sin(theta) * rx + std::cos(theta) * ry;
    worst = std::max(
        {worst, std::fabs(x(i, 0) - ex), std::fabs(x(i, 1) - ey), std::fabs(x(i, 2) - x0(i, 2))});
  }
  worst = Comm::world().maxAll(worst);
  if (Comm::world().root())
    std::printf(
        "[ RigidBody ] rigid shell turned by %.6f rad at t = %.3f ms: largest node error %.2e mm\n",
        theta, t, worst);
  EXPECT_NEAR(t, 2.0, 1e-12);
  EXPECT_LT(worst, 1e-9);
}
