cmake_minimum_required(VERSION 3.24)
project(Shrike VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Instruction set. The pair loops are scalar floating-point code whose speed depends on fused
# multiply-add and the wider register file: x86-64-v3 (AVX2, FMA; every x86 server since 2013)
# takes about 17 % fewer instructions and 15-20 % less time on the SPH step than the baseline
# x86-64 (docs/performance.md). "auto" uses it when this machine runs it (checked by running a
# probe), "" keeps the compiler's default, any other value is passed to -march.
set(SHRIKE_ARCH "auto" CACHE STRING "Target instruction set: auto, empty (compiler default) or a -march value")
if(SHRIKE_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs("
    int main() {
      __builtin_cpu_init();
      return (__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") &&
              __builtin_cpu_supports(\"bmi2\")) ? 0 : 1;
    }" SHRIKE_HOST_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(SHRIKE_HOST_RUNS_X86_64_V3)
    set(SHRIKE_MARCH "x86-64-v3")
  else()
    set(SHRIKE_MARCH "")
  endif()
else()
  set(SHRIKE_MARCH "${SHRIKE_ARCH}")
endif()
if(SHRIKE_MARCH)
  add_compile_options(-march=${SHRIKE_MARCH})
  message(STATUS "Shrike: building for -march=${SHRIKE_MARCH} (SHRIKE_ARCH=${SHRIKE_ARCH})")
else()
  message(STATUS "Shrike: building for the compiler's default instruction set")
endif()

option(SHRIKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SHRIKE_SANITIZE)
  # -O1 -g1 (line tables for the reports): the usual sanitizer build, and it compiles much
  # faster than -O2 -g, which matters for CI on 2 cores.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- The stack: Debian bookworm packages (see scripts/setup) ----------------------------------
find_package(MPI REQUIRED COMPONENTS C CXX)
# Zoltan2's config includes every Trilinos package's config: needs trilinos-all-dev + scotch.
find_package(Trilinos REQUIRED COMPONENTS Zoltan2Core Kokkos Teuchos)
find_package(GTest REQUIRED)
find_library(EXODUS_LIB NAMES exoIIv2c exodus REQUIRED)
find_path(EXODUS_INC exodusII.h REQUIRED)
find_library(NETCDF_LIB netcdf REQUIRED)
find_path(NETCDF_INC netcdf.h REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Parallel HDF5 (checkpoints): Debian's libhdf5-openmpi-dev.
find_path(HDF5_MPI_INC hdf5.h PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH REQUIRED)
find_library(HDF5_MPI_LIB NAMES hdf5_openmpi PATHS /usr/lib/x86_64-linux-gnu/hdf5/openmpi
             /usr/lib/x86_64-linux-gnu REQUIRED)

add_library(shrike_stack INTERFACE)
# Trilinos headers are third-party: include them as system headers to keep our warnings ours.
target_include_directories(shrike_stack SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS}
                           ${Trilinos_TPL_INCLUDE_DIRS} ${EXODUS_INC} ${NETCDF_INC})
# Trilinos_LIBRARIES, not Trilinos_TPL_LIBRARIES (the latter names libraries Debian lacks).
target_link_libraries(shrike_stack INTERFACE ${Trilinos_LIBRARIES} ${EXODUS_LIB} ${NETCDF_LIB}
                      MPI::MPI_CXX)

set(SHRIKE_WARNINGS -Wall -Wextra -Wshadow -Wno-unused-parameter)

# One library target per part. Components register themselves from static initialisers, so the
# apps link the module libraries whole (see shrike_all below).
function(shrike_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${SHRIKE_WARNINGS})
endfunction()

# Our libraries always link to each other whole (one feature for every reference to them).
function(shrike_link target)
  foreach(dep ${ARGN})
    target_link_libraries(${target} PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,${dep}>")
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(modules/materials)
add_subdirectory(modules/sph)
add_subdirectory(modules/fem)
add_subdirectory(modules/contact)

# Everything a program needs: core and every module, archives linked whole so that each
# component's self-registration is kept by the linker.
add_library(shrike_all INTERFACE)
foreach(lib shrike_core shrike_materials shrike_sph shrike_fem shrike_contact)
  target_link_libraries(shrike_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${lib}>")
endforeach()
target_link_libraries(shrike_all INTERFACE shrike_stack)

add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
add_subdirectory(docs)
