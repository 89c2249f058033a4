// The SPH solver: one component for all SPH parts (theory.md §2). It joins the phases
//   neighbours -> rates (eqs. 12, 15, 16; rho and h advanced) -> materials (stress, EOS)
//   -> forces (eqs. 13, 14) -> update (e advanced)
// and bounds the time step by eqs. (18)-(19).
#pragma once

#include <vector>

#include "core/Component.hpp"
#include "modules/sph/NeighbourList.hpp"

namespace shrike {

struct SphOptions {
  double linearViscosity = 1.0;     // a
  double quadraticViscosity = 2.0;  // b
  double cfl = 0.3;                 // C_sph
  double skinFactor = 0.1;          // Verlet skin, as a fraction of the largest initial h
  double hMargin = 0.05;            // growth of h tolerated before a rebuild
  bool gradientCorrection = true;   // first-order consistent velocity gradient
  bool fluidForm = false;           // (sigma_i + sigma_k)/(rho_i rho_k) instead of /rho^2
  bool renormalized = false;        // B^{-1}-corrected kernel gradients in every sum
  double minDensityRatio = 1e-3;    // density floor, as a fraction of the material's density
  bool reproducible = true;         // pair sums in key order (Parallel/Reproducible)
};

class SphSolver : public Component {
 public:
  explicit SphSolver(const SphOptions& o) : opt_(o) {}
  std::string name() const override { return "SPH"; }
  std::vector<Phase> phases() const override {
    return {Phase::Neighbours, Phase::Rates, Phase::Materials, Phase::Forces, Phase::Update};
  }
  void run(Phase phase, Model& model) override;
  // Ghosts need positions and velocities for the search and the rates, the density and h
  // that the rates advanced, and the stress, for the momentum sum.
  std::vector<std::pair<Phase, FieldGroup>> ghostFields() const override {
    // The partners' B^{-1} only where the forces read it (the renormalized form, eq. 13c).
    std::vector<std::pair<Phase, FieldGroup>> g = {{Phase::Neighbours, FieldGroup::Kinematics},
                                                   {Phase::Forces, FieldGroup::State},
                                                   {Phase::Forces, FieldGroup::Stress}};
    if (opt_.renormalized) g.push_back({Phase::Forces, FieldGroup::Correction});
    return g;
  }
  double stableTimeStep(const Model& model) const override;
  std::string timeStepItem(const Model& model) const override;
  bool needsRebuild(const Model& model) const override;
  double interactionRange(const Model& model) const override;
  void loadState(const StateReader& r, Model& model) override;

  // The largest initial h of a part (sets the Verlet skin).
  void noteInitialH(double h0max);
  // Per part: h bounds relative to h0, and the speed above which a particle is deactivated
  // (0: never).
  void setPartLimits(int part, double hmin, double hmax, double vmax = 0);
  const NeighbourList& neighbours() const { return list_; }
  const SphOptions& options() const { return opt_; }

  // The phases, callable one by one (tests).
  void buildNeighbours(Model& model);
  // The list of the pair loops from positions x and lengths h, with skinFactor x the skin
  // (public: it holds device lambdas).
  NeighbourList pairList(const Vec3View& x, const ScalarView& h, const ParticleSet& P,
                         double skinFactor = 1);
  void computeRates(Model& model);
  void updateMaterials(Model& model);
  void computeForces(Model& model);
  void advanceEnergy(Model& model);
  // Particles (owned and ghosts) faster than their part's maximum velocity are deactivated.
  void deactivateFast(Model& model);

 private:
  SphOptions opt_;
  NeighbourList list_;
  // numOwned when the skin reference (ParticleSet xb, hb) was set; kRestored after a restart
  // read it (valid for the particles the restart places on this rank).
  static constexpr int kRestored = -2;
  int builtFor_ = -1;
  double skin_ = -1;
  std::vector<double> hmin_, hmax_, vmax_;
  ScalarView divv_;
  ScalarView densityFloor_;  // per material: minDensityRatio x its reference density
  // Scratch of the pair passes, shared by the rates and the forces (one is dead when the other
  // runs): a packed record per particle, ghosts included (rates: midpoint position, velocity,
  // h, volume, mass; forces: position, velocity, h, rho, c, m, stress term), and the sums per
  // owned particle (17 for the rates, 4 for the forces).
  template <int N>
  using Scratch = Kokkos::View<double* [N], Kokkos::LayoutRight, MemSpace,
                               Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
  template <int N>
  Scratch<N> packScratch(int count);
  template <int N>
  Scratch<N> sumScratch(int count);  // zeroed
  Kokkos::View<double*, MemSpace> pack_, sums_;

 public:
  // Bytes held by the solver's scratch views (the benchmark's memory per particle counts them).
  double scratchBytes() const;
};

// The model's SPH solver, created on first use from the "SPH" input section.
SphSolver& sphSolver(Model& model);

}  // namespace shrike
