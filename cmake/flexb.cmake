# Helpers shared by every module, test and benchmark.

# Warnings: errors on the project's own code only (Eigen, GoogleTest and toml++ are SYSTEM).
add_library(flexb_warnings INTERFACE)
target_compile_options(flexb_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
  # GCC 12 at -O2/-O3 reports false -Wrestrict inside libstdc++'s std::string operator+
  # (a known false positive of GCC 12, fixed in GCC 13); it fired on correct code in output.cpp
  # and the tests.
  # Only the optimised (Release) build sees it; every other warning stays an error.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<CONFIG:Release>>:-Wno-restrict>)

# flexb_module(NAME <module> [SOURCES ...] [USES <module>...] [EXTERNAL <target>...])
# Defines the static library flexb_<module> from src/<module>/. Headers are included as
# "module/header.hpp". USES lists other flexb modules (the uses-relation); EXTERNAL lists
# third-party targets (only linear_algebra/linear_solvers may list Eigen3::Eigen).
function(flexb_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;USES;EXTERNAL" ${ARGN})
  set(target flexb_${M_NAME})
  if(M_SOURCES)
    add_library(${target} STATIC ${M_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope} ${PROJECT_SOURCE_DIR}/src)
  foreach(u IN LISTS M_USES)
    target_link_libraries(${target} ${scope} flexb_${u})
  endforeach()
  foreach(e IN LISTS M_EXTERNAL)
    target_link_libraries(${target} ${scope} ${e})
  endforeach()
  if(M_SOURCES)
    target_link_libraries(${target} PRIVATE flexb_warnings)
  endif()
endfunction()

# flexb_test(NAME <name> SOURCES ... USES <module>... [LABELS ...])
# A GoogleTest executable; each TEST becomes a CTest test. Every TEST must be preceded by a
# "// @req R-..." comment naming the requirement(s) it verifies (checked by tools/trace).
function(flexb_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;USES;LABELS;EXTERNAL" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE GTest::gtest GTest::gtest_main flexb_warnings)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  foreach(u IN LISTS T_USES)
    target_link_libraries(${T_NAME} PRIVATE flexb_${u})
  endforeach()
  foreach(e IN LISTS T_EXTERNAL)
    target_link_libraries(${T_NAME} PRIVATE ${e})
  endforeach()
  # FLEXB_TEST_PEERS: 1 when the peer solvers are built in (SUNDIALS found), 0 otherwise; a test
  # of one configuration is compiled only in it, so that no test is skipped at run time.
  target_compile_definitions(${T_NAME} PRIVATE
    FLEXB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXB_BINARY_DIR="${PROJECT_BINARY_DIR}"
    FLEXB_TEST_PEERS=$<BOOL:${FLEXB_HAVE_SUNDIALS}>)
  # FLEXB_TEST_CXX_FLAGS: options for the test program's own sources only, after
  # CMAKE_CXX_FLAGS (preset check: see the reason there).
  if(FLEXB_TEST_CXX_FLAGS)
    separate_arguments(test_flags UNIX_COMMAND "${FLEXB_TEST_CXX_FLAGS}")
    target_compile_options(${T_NAME} PRIVATE ${test_flags})
  endif()
  set(props TIMEOUT 900)
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()

# flexb_test_properties(<test> <property> <value> [<property> <value>...])
# Sets properties of one test of a flexb_test executable, e.g. the CTest fixture it needs
# (FIXTURES_REQUIRED). Those tests are discovered when CTest runs (PRE_TEST), so the properties
# are set by a script CTest reads after the discovery; call this after the flexb_test. CTest
# ignores a name the discovery does not find: a test that reads a fixture's files must fail
# when they are missing.
function(flexb_test_properties test)
  string(MAKE_C_IDENTIFIER "${test}" id)
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${id}_properties.cmake")
  set(args "")
  foreach(a IN LISTS ARGN)
    string(APPEND args " [==[${a}]==]")
  endforeach()
  file(WRITE "${script}" "set_tests_properties([==[${test}]==] PROPERTIES${args})\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

# flexb_unity_suppressions(<directory>)
# The CI build (preset check) is a unity build (CMAKE_UNITY_BUILD): each target's sources are
# compiled in batches, one generated file #including several .cpp (NFR-CI-2), and clang-tidy
# checks those batches (tools/check). The one finding that such a generated file has by
# construction — bugprone-suspicious-include on its own #include of a .cpp — is suppressed there,
# on the generated line only; every check still runs on every line of src/. Walks <directory>
# and its subdirectories, so it covers every target, also those not made by the helpers above.
function(flexb_unity_suppressions dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY" AND NOT type STREQUAL "UTILITY")
      set_property(TARGET ${t} PROPERTY UNITY_BUILD_CODE_BEFORE_INCLUDE
                   "// NOLINTNEXTLINE(bugprone-suspicious-include)")
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    flexb_unity_suppressions(${d})
  endforeach()
endfunction()

# flexb_test_costs(<directory> <test> <seconds> [<test> <seconds>...])
# The expected CPU seconds of long tests of <directory> (relative to the project) in the CI build,
# as CTest's COST property: under -j, CTest starts the most costly tests first, so that a long
# test does not start last and leave the other core idle (a fresh clone has no CTest cost data;
# after a run CTest's own measurements take over). For tests that GoogleTest discovers when CTest
# runs (the properties are set by a script CTest reads after the discovery, as
# flexb_test_properties does); an add_test test sets its COST where it is added.
function(flexb_test_costs dir)
  set(lines "")
  set(args ${ARGN})
  list(LENGTH args n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET args ${i} test)
    list(GET args ${j} cost)
    string(APPEND lines "set_tests_properties([==[${test}]==] PROPERTIES COST ${cost})\n")
  endforeach()
  string(MAKE_C_IDENTIFIER "${dir}" id)
  set(script "${PROJECT_BINARY_DIR}/${id}_costs.cmake")
  file(WRITE "${script}" "${lines}")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()
