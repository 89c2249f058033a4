// The one place where Shrike chooses its Kokkos spaces and declares its view types.
// Every kernel in the code runs in ExecSpace over views declared here, so that the same
// source builds against a Serial, OpenMP or CUDA Kokkos (Debian's has only Serial).
#pragma once

#include <Kokkos_Core.hpp>

namespace shrike {

// Device math: Kokkos 3.x keeps it in Kokkos::Experimental, 4.x in Kokkos.
namespace kmath {
#if KOKKOS_VERSION >= 40000
using Kokkos::cbrt;
using Kokkos::ceil;
using Kokkos::exp;
using Kokkos::fabs;
using Kokkos::isfinite;
using Kokkos::log;
using Kokkos::pow;
using Kokkos::sqrt;
#else
using Kokkos::Experimental::cbrt;
using Kokkos::Experimental::ceil;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::isfinite;
using Kokkos::Experimental::log;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sqrt;
#endif
}  // namespace kmath

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using HostSpace = Kokkos::HostSpace;
using Layout = Kokkos::LayoutRight;  // a particle's components side by side (x, y, z in one line)

using Real = double;
using GlobalId = long long;  // global ids of particles, nodes and elements (Exodus uses 64-bit)

// Per-item scalars and small vectors (owned items first, ghosts after).
using ScalarView = Kokkos::View<Real*, Layout, MemSpace>;
using IntView = Kokkos::View<int*, Layout, MemSpace>;
using GidView = Kokkos::View<GlobalId*, Layout, MemSpace>;
using Vec3View = Kokkos::View<Real* [3], Layout, MemSpace>;
// Symmetric tensors in Voigt order xx, yy, zz, xy, yz, zx.
using SymTensorView = Kokkos::View<Real* [6], Layout, MemSpace>;
// Full 3x3 tensors, row-major in the last index: (i, 3*a+b).
using TensorView = Kokkos::View<Real* [9], Layout, MemSpace>;
using Int2DView = Kokkos::View<int**, Layout, MemSpace>;
// Per-element operators: the hex8 volume gradient B_a, (element, 8 x-components then 8 y then 8 z).
using Hex8GradientView = Kokkos::View<Real* [24], Layout, MemSpace>;

template <class V>
using HostMirror = typename V::HostMirror;

using RangePolicy = Kokkos::RangePolicy<ExecSpace>;

// The components of one item of a per-item view: 1 for rank 1, extent(1) for rank 2.
template <class V>
KOKKOS_INLINE_FUNCTION constexpr int componentsOf(const V& v) {
  if constexpr (int(V::rank) == 1)
    return 1;
  else
    return int(v.extent(1));
}

// Component c of item i of a per-item view, of rank 1 (c = 0) or 2: one kernel for both ranks,
// with no `if constexpr` in the kernel (CUDA's device lambdas cannot first capture inside one).
template <class V>
KOKKOS_INLINE_FUNCTION typename V::reference_type component(const V& f, int i, int c) {
  if constexpr (int(V::rank) == 1)
    return f(i);
  else
    return f(i, c);
}

// Fully unrolls a short loop of known trip count (the 8 nodes of an element, the 3 components of
// a vector): a kernel then compiles to straight-line code with the constant tables folded in.
// GCC, Clang and NVCC all honour it.
#define SHRIKE_UNROLL _Pragma("GCC unroll 8")

}  // namespace shrike
