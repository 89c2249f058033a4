#include "core/Particles.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace shrike {

void ParticleSet::resize(int n) {
  int count = 0;
  forEachField([&](auto&) { ++count; });
  if (count != kNumFields)
    throw std::logic_error("ParticleSet: forEachField has " + std::to_string(count) +
                           " fields but kFieldNames " + std::to_string(kNumFields) + " names");
  int k = 0;
  forEachField([&](auto& view) {
    using V = std::decay_t<decltype(view)>;
    if (view.data() == nullptr)
      view = V(std::string("particles.") + kFieldNames[k], n);
    else
      Kokkos::resize(view, n);
    ++k;
  });
}

int ParticleSet::appendOwned(int n) {
  if (numGhost != 0) throw std::logic_error("appendOwned with ghosts present");
  const int first = numOwned;
  if (first + n > capacity()) resize(first + n);
  numOwned += n;
  return first;
}

namespace {
template <class V>
void permuteView(V& view, const IntView& perm, int n) {
  V tmp(Kokkos::view_alloc(Kokkos::WithoutInitializing, view.label()), view.layout());
  Kokkos::deep_copy(tmp, view);
  if constexpr (V::rank == 1) {
    Kokkos::parallel_for(
        "shrike::permute_particles", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i) { view(i) = tmp(perm(i)); });
  } else {
    const int nc = int(view.extent(1));
    Kokkos::parallel_for(
        "shrike::permute_particles", RangePolicy(0, n), KOKKOS_LAMBDA(int i) {
          for (int c = 0; c < nc; ++c) view(i, c) = tmp(perm(i), c);
        });
  }
}
}  // namespace

void ParticleSet::permuteOwned(const IntView& perm) {
  const int n = numOwned;
  forEachField([&](auto& view) { permuteView(view, perm, n); });
}

}  // namespace shrike
