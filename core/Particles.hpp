// Particle data: one structure of arrays in Kokkos views, owned particles first [0, numOwned),
// ghosts after [numOwned, numOwned + numGhost). After the neighbour search's sort, the owned
// particles of one grid cell are a contiguous range.
#pragma once

#include <cstdint>

#include "core/Views.hpp"

namespace shrike {

// Particle status: active particles interact; eroded (failed at the material's plastic strain)
// and deactivated (faster than their part's maximum velocity) ones do not, and stay in the
// output with their status. A dormant particle (no mass, at rest) waits for its parent solid
// element to fail and turn into particles (theory.md §4.6); elements so converted take the
// status kConverted (the same value: for elements, eroded and given to particles).
enum ParticleStatus : int {
  kActive = 0,
  kEroded = 1,
  kDeactivated = 2,
  kDormant = 3,
  kConverted = 3
};

// Groups of fields that move together when ghosts are refreshed (theory.md §6): each is sent
// just before the phase that reads it on ghosts.
enum class FieldGroup {
  Kinematics,  // x, v, vs, h: before the neighbour search and the rates
  State,       // rho, h: after the rates advanced them, before the forces
  Correction,  // Binv: after the rates, before forces that read the partner's (renormalized form)
  Stress,      // p, c, S, status: after the materials, before the momentum sum
  All,         // every field: when a ghost is created
};

struct ParticleSet {
  int numOwned = 0;
  int numGhost = 0;
  int size() const { return numOwned + numGhost; }

  // Kinematics (central difference: v is the half-step velocity v^{n-1/2}).
  Vec3View x, v, a;
  Vec3View vs;  // velocity at the integer time t^n, extrapolated from v^{n-1/2} and v^{n+1/2}
  Vec3View x0;  // reference position, for the DISPL output
  // Position and smoothing length at the last neighbour-list build: the Verlet skin's
  // reference (fields, so that they move with their particle and enter the checkpoint).
  Vec3View xb;
  ScalarView hb;
  // State.
  ScalarView m;            // mass (constant)
  ScalarView rho;          // density
  ScalarView e;            // specific internal energy
  ScalarView h;            // smoothing length
  ScalarView h0;           // initial smoothing length (HMIN/HMAX bounds are relative to it)
  ScalarView p;            // pressure
  ScalarView c;            // sound speed
  ScalarView epsp;         // equivalent plastic strain
  ScalarView damage;       // Johnson-Cook damage D (theory.md eq. (58))
  ScalarView temperature;  // K (theory.md eq. (26b)); 0 for materials without one
  // Contact history (theory.md eq. (52b)): the interface that holds the particle (0: none), its
  // gap at the last step (< 0 while in contact) and the part of it not counted (<= 0).
  IntView contactOwner;
  ScalarView contactGap, contactOffset;
  SymTensorView S;  // deviatoric stress (Voigt xx yy zz xy yz zx)
  // Rates (theory.md eqs. 12-16).
  ScalarView drho, de;
  SymTensorView D;  // strain rate
  Vec3View W;       // spin (the three independent components of R: yz, zx, xy)
  TensorView Binv;  // kernel-gradient renormalisation B^{-1} (theory.md eq. 15a; I if unused)
  // Identity and bookkeeping.
  GidView gid;
  IntView material, part, status, neighbours;
  Kokkos::View<std::uint32_t*, Layout, MemSpace> sets;  // bit k: member of particle set k
  // The global order of the items on this rank, for sums that do not depend on the
  // decomposition (theory.md §6.4): gid * 64 + the mirror planes an image was reflected in
  // (bit k: plane k). Set at every rebuild by the scheduler, for owned and ghost items; not a
  // field (it is not migrated, saved or output).
  GidView key;
  static constexpr int kMaxMirrorPlanes = 6;
  // The key of a particle (not a mirror image) of global id `gid`.
  static KOKKOS_INLINE_FUNCTION GlobalId orderKey(GlobalId gid) {
    return gid * (GlobalId(1) << kMaxMirrorPlanes);
  }

  // Calls f(view) for every per-particle view: one list, so that resizing, permuting and
  // packing for migration can never forget a field.
  template <class F>
  void forEachField(F&& f) {
    f(x), f(v), f(a), f(vs), f(x0), f(xb), f(hb), f(m), f(rho), f(e), f(h), f(h0), f(p), f(c),
        f(epsp), f(S);
    f(drho), f(de), f(D), f(W), f(Binv), f(gid), f(material), f(part), f(status), f(neighbours),
        f(sets);
    f(damage), f(temperature);
    f(contactOwner), f(contactGap), f(contactOffset);
  }
  // The names of the views in forEachField's order (view labels "particles.<name>", messages).
  static constexpr const char* kFieldNames[] = {"x",           "v",
                                                "a",           "vs",
                                                "x0",          "xb",
                                                "hb",          "m",
                                                "rho",         "e",
                                                "h",           "h0",
                                                "p",           "c",
                                                "epsp",        "S",
                                                "drho",        "de",
                                                "D",           "W",
                                                "Binv",        "gid",
                                                "material",    "part",
                                                "status",      "neighbours",
                                                "sets",        "damage",
                                                "temperature", "contact_owner",
                                                "contact_gap", "contact_offset"};
  // One name per field of forEachField (checked by the Particles unit test).
  static constexpr int kNumFields = int(sizeof(kFieldNames) / sizeof(kFieldNames[0]));

  template <class F>
  void forEachFieldOf(FieldGroup g, F&& f) {
    switch (g) {
      case FieldGroup::Kinematics:
        f(x), f(v), f(vs), f(h);
        break;
      case FieldGroup::State:
        f(rho), f(h);
        break;
      case FieldGroup::Correction:
        f(Binv);
        break;
      case FieldGroup::Stress:
        f(p), f(c), f(S), f(status);
        break;
      case FieldGroup::All:
        forEachField(f);
        break;
    }
  }

  // Resizes every view to hold `n` items, keeping the first min(n, old) items.
  void resize(int n);
  int capacity() const { return int(m.extent(0)); }
  // Appends `n` owned particles (zero-initialised, status active); returns the first index.
  // Only valid while there are no ghosts.
  int appendOwned(int n);
  // Reorders the owned particles: new position i holds old particle perm(i).
  void permuteOwned(const IntView& perm);
};

}  // namespace shrike
