# One GoogleTest executable with an MPI + Kokkos main; ctest runs each suite at 1 and at 2 ranks.
set(SHRIKE_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)

file(GLOB SHRIKE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(shrike_tests main.cpp ${SHRIKE_TEST_SOURCES})
target_link_libraries(shrike_tests PRIVATE shrike_all GTest::gtest)
target_compile_options(shrike_tests PRIVATE ${SHRIKE_WARNINGS})
target_compile_definitions(shrike_tests PRIVATE
  SHRIKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHRIKE_BINARY_DIR="${PROJECT_BINARY_DIR}")

# shrike_gtest(<suite> [LABELS ...] [RANKS 1 2]): registers `<suite>.*` (and the parametrised
# `*/<suite>.*`) at each rank count.
function(shrike_gtest suite)
  cmake_parse_arguments(T "" "" "LABELS;RANKS" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY SHRIKE_GTEST_SUITES ${suite})
  if(NOT T_RANKS)
    set(T_RANKS 1 2)
  endif()
  foreach(np ${T_RANKS})
    set(name "${suite}.np${np}")
    add_test(NAME ${name}
      COMMAND ${SHRIKE_MPIEXEC} -np ${np} $<TARGET_FILE:shrike_tests> --gtest_filter=${suite}.*:*/${suite}.*
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set(labels ${T_LABELS})
    if(np GREATER 1)
      list(APPEND labels np2)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" PROCESSORS ${np} TIMEOUT 600)
  endforeach()
endfunction()

# shrike_cli_test(<name> COMMAND ... [LABELS ...] [WILL_FAIL] [PASS_REGEX r]): a run of a program.
function(shrike_cli_test name)
  cmake_parse_arguments(T "WILL_FAIL" "PASS_REGEX;NP" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND ${T_COMMAND} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
  if(T_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS_REGEX}")
  endif()
  if(T_WILL_FAIL)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

# shrike_expect_error(<name> [EXIT n] [NP n] [LABELS ...] [FIXTURES ...] MATCH regex... COMMAND ...):
# a run that must fail cleanly (exit code != 0, or n; no crash, abort or stack trace) and print
# a message matching every regex (grep -E); see expect_error.sh. EXIT 0 checks a successful run.
function(shrike_expect_error name)
  cmake_parse_arguments(T "" "EXIT;NP" "MATCH;COMMAND;LABELS;FIXTURES" ${ARGN})
  set(exit)
  if(DEFINED T_EXIT)
    set(exit --exit ${T_EXIT})
  endif()
  set(launch)
  set(np 1)
  if(T_NP)
    set(launch ${SHRIKE_MPIEXEC} -np ${T_NP})
    set(np ${T_NP})
  endif()
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh ${exit} ${T_MATCH} -- ${launch} ${T_COMMAND}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(labels ${T_LABELS})
  if(np GREATER 1)
    list(APPEND labels np2)
  endif()
  # A bad input must not hang (a rank waiting in a collective the others never reach).
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" PROCESSORS ${np} TIMEOUT 120)
  if(T_FIXTURES)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURES}")
  endif()
endfunction()

# ParaView for the results checks (tests/paraview); part of the stack (scripts/setup installs it):
# when missing, those tests fail rather than skip.
find_program(SHRIKE_PVPYTHON pvpython)
find_program(SHRIKE_XVFB_RUN xvfb-run)

include(${CMAKE_CURRENT_SOURCE_DIR}/Tests.cmake)

# Every suite of tests/unit/*.cpp must be registered above (Tests.cmake): the glob compiles a new
# test file, but ctest would never run a suite it does not name (issue 21 §5).
get_property(shrike_registered GLOBAL PROPERTY SHRIKE_GTEST_SUITES)
foreach(source ${SHRIKE_TEST_SOURCES})
  file(STRINGS ${source} lines REGEX "^(TEST|TEST_F|TEST_P|TYPED_TEST)\\(")
  foreach(line ${lines})
    string(REGEX REPLACE "^[A-Z_]+\\(([A-Za-z0-9_]+),.*" "\\1" suite "${line}")
    if(NOT suite IN_LIST shrike_registered)
      get_filename_component(file ${source} NAME)
      message(FATAL_ERROR "tests/unit/${file}: suite '${suite}' is not registered: add "
                          "shrike_gtest(${suite} LABELS ...) to tests/Tests.cmake, or ctest never runs it")
    endif()
  endforeach()
endforeach()

# The C++ sources follow .clang-format (issue 21 §5): a test, so that CI fails on a file that
# does not (`clang-format -i FILE` fixes it). clang-format comes with scripts/setup.
find_program(SHRIKE_CLANG_FORMAT clang-format)
file(GLOB_RECURSE SHRIKE_FORMATTED CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.hpp
     ${PROJECT_SOURCE_DIR}/modules/*.cpp ${PROJECT_SOURCE_DIR}/modules/*.hpp
     ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.hpp
     ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp)
if(SHRIKE_CLANG_FORMAT)
  add_test(NAME format.check COMMAND ${SHRIKE_CLANG_FORMAT} --dry-run --Werror
                                     ${SHRIKE_FORMATTED})
  set_tests_properties(format.check PROPERTIES LABELS unit)
else()
  message(WARNING "clang-format not found: the format check (format.check) is not registered; "
                  "scripts/setup installs it")
endif()

# Physics never starts a collective (issue 21 part 2): no MPI, Comm or reduction call in modules/.
add_test(NAME layering.no_collectives
         COMMAND ${PROJECT_SOURCE_DIR}/tests/layering/check_no_collectives ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.no_collectives PROPERTIES LABELS unit)

# The kernels compile for CUDA (issue 21 §3): every kernel translation unit through nvcc's front
# end with Kokkos's CUDA macros (tests/cuda/check_kernels). Debian's Kokkos has no CUDA backend,
# so this is the check that a CUDA build elsewhere would not stop on our device lambdas. nvcc is
# not a Debian package: where it is missing the check is not registered.
find_program(SHRIKE_NVCC nvcc PATHS /usr/local/cuda/bin)
if(SHRIKE_NVCC)
  set(SHRIKE_NVCC_FLAGS -I${PROJECT_SOURCE_DIR} -I${PROJECT_BINARY_DIR}/generated)
  set(dirs ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS} ${EXODUS_INC} ${NETCDF_INC}
           ${MPI_CXX_INCLUDE_DIRS} ${HDF5_MPI_INC})
  list(REMOVE_DUPLICATES dirs)
  list(REMOVE_ITEM dirs /usr/include)  # the compiler's own: -isystem would reorder it
  foreach(dir ${dirs})
    list(APPEND SHRIKE_NVCC_FLAGS -isystem ${dir})
  endforeach()
  add_test(NAME cuda.kernels COMMAND ${PROJECT_SOURCE_DIR}/tests/cuda/check_kernels ${SHRIKE_NVCC}
                                     ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} ${SHRIKE_NVCC_FLAGS})
  set_tests_properties(cuda.kernels PROPERTIES LABELS unit)
else()
  message(STATUS "nvcc not found: the CUDA compile check of the kernels (cuda.kernels) is not "
                 "registered")
endif()
