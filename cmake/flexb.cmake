# Helpers shared by every module, test and benchmark.

# Warnings: errors on the project's own code only (Eigen, GoogleTest and toml++ are SYSTEM).
add_library(flexb_warnings INTERFACE)
target_compile_options(flexb_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
  # GCC 12 at -O2/-O3 reports false -Wrestrict inside libstdc++'s std::string operator+
  # (GCC bug 105651, fixed in GCC 13); it fired on correct code in output.cpp and the tests.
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
  target_compile_definitions(${T_NAME} PRIVATE
    FLEXB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(props TIMEOUT 900)
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()
