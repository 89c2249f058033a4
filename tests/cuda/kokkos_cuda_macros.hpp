// Kokkos's CUDA expansion of its portability macros (Kokkos_Macros.hpp with KOKKOS_ENABLE_CUDA),
// forced in after Debian's Serial-only Kokkos: check_kernels compiles each kernel translation
// unit with nvcc's front end and this header, so the device lambdas a CUDA build of Kokkos
// refuses fail here too (issue 21 §3). Not part of any build.
#include <Kokkos_Core.hpp>

#undef KOKKOS_LAMBDA
#define KOKKOS_LAMBDA [=] __host__ __device__
#undef KOKKOS_CLASS_LAMBDA
#define KOKKOS_CLASS_LAMBDA [ =, *this ] __host__ __device__
#undef KOKKOS_FUNCTION
#define KOKKOS_FUNCTION __host__ __device__
#undef KOKKOS_INLINE_FUNCTION
#define KOKKOS_INLINE_FUNCTION __host__ __device__ inline
#undef KOKKOS_FORCEINLINE_FUNCTION
#define KOKKOS_FORCEINLINE_FUNCTION __host__ __device__ inline
