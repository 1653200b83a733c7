# flexb — dynamics and stability of flexible extendible beams (after Stylianou 1993).
# Each module under src/<module>/ is one static library flexb_<module>; its CMakeLists
# declares the modules it USES, so the uses-relation of module-guide/ is checked by the linker.
cmake_minimum_required(VERSION 3.25)
project(flexb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A static library's objects need no other library built first: without this the Makefile
# generator compiles the module chain (contracts -> linear_algebra -> linear_solvers -> ...) one
# library after another, leaving the second core idle for much of every CI build (NFR-CI-2).
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

option(FLEXB_BUILD_TESTS "Build the unit, module and verification tests" ON)
option(FLEXB_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(FLEXB_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FLEXB_WITH_SUNDIALS
       "Build the peer solvers of flexb accuracy --peers (SUNDIALS 6 CVODE and IDA) when found" ON)
set(FLEXB_TEST_CXX_FLAGS "" CACHE STRING
    "Compiler options for the test programs' own sources only (after CMAKE_CXX_FLAGS)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
# toml++'s implementation is compiled into flexb, once: the static library tomlplusplus_compiled
# (src/problem_definition/CMakeLists.txt). Debian ships it only as the shared libtomlplusplus.so,
# which a start of flexb mapped and relocated (NFR-CLI-1). Users of toml++ link that target, not
# the package's tomlplusplus::tomlplusplus, which links the shared library.
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Optional: SUNDIALS 6 (Debian libsundials-dev, tools/setup) for the peer solvers of
# src/peer_solvers. Absent (or FLEXB_WITH_SUNDIALS=OFF): flexb is built without them and
# `flexb accuracy --peers` says so (exit 2). SUNDIALS 7 changed the calls used (SUNContext,
# the error handler), so only a 6.x is taken. Its static libraries are linked (Debian ships
# them; src/peer_solvers/CMakeLists.txt says why).
set(FLEXB_HAVE_SUNDIALS OFF)
if(FLEXB_WITH_SUNDIALS)
  find_package(SUNDIALS 6 CONFIG QUIET)
  if(SUNDIALS_FOUND AND SUNDIALS_VERSION VERSION_LESS 7 AND TARGET SUNDIALS::cvode_static
     AND TARGET SUNDIALS::ida_static)
    set(FLEXB_HAVE_SUNDIALS ON)
  endif()
endif()
message(STATUS "flexb: peer solvers (SUNDIALS CVODE, IDA): ${FLEXB_HAVE_SUNDIALS}")

include(cmake/flexb.cmake)

# Modules: every folder of src/ with a CMakeLists.txt.
file(GLOB flexb_module_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/src/*)
foreach(dir IN LISTS flexb_module_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(FLEXB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(top tests verification)
    file(GLOB flexb_test_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/${top}/*)
    foreach(dir IN LISTS flexb_test_dirs)
      if(EXISTS ${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
      endif()
    endforeach()
  endforeach()
  # The traceability gate (tools/trace) runs as a test of its own.
  add_test(NAME traceability
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/trace
                   --out ${PROJECT_BINARY_DIR}/traceability.md)
  # Only linear_algebra and linear_solvers may include Eigen (module guide, uses-relation).
  add_test(NAME eigen_hidden
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-eigen-hidden
                   ${PROJECT_SOURCE_DIR})
  # The long GoogleTest tests, longest first (relative costs: seconds of a release run;
  # cmake/flexb.cmake). The add_test tests verify_report and readme_commands have theirs where
  # they are added.
  flexb_test_costs(tests/flexb FlexbRun.PlotsArePngs 16
                   FlexbSweep.RunLateRatioAndMap 13 FlexbAccuracy.WritesTheCsvTheSummaryAndThePlot 9
                   FlexbAccuracy.MethodsAndPlotOptions 9 FlexbSweep.StabilityThreadsMpiSerial 7
                   FlexbStability.PipeLociAndPlot 6)
  flexb_test_costs(tests/documents References.NothingOutsideTheRepositoryIsCited 4)
  flexb_test_costs(tests/output Plot.EveryKindDrawsAPng 16)
  flexb_test_costs(tests/parameter_sweep SweepMap.CurvesAndHeatMap 10)
  flexb_test_costs(verification/stability
                   CantileverPipeExact.FiniteElementsConvergeToTheCharacteristicEquation 12
                   Chapter5Tables.Tables5_8And5_9AreSensitiveToEIOverRhoA 10
                   StabilityConvergence.Table5_1CoalescencesConverge 7
                   Chapter5Tables.Table5_4TipMassAndCoupledModeFlutter 5
                   Chapter5Tables.Tables5_8And5_9AxialAcceleration 5)
endif()

if(FLEXB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()

# The CI build is a unity build (preset check): its generated batch files carry the one
# suppression a batch file needs (cmake/flexb.cmake). A source whose file-local names clash with
# those of an earlier source of its target (a redefinition, or -Wshadow) compiles on its own;
# each entry names the clash. Rename the name and remove the entry.
if(CMAKE_UNITY_BUILD)
  flexb_unity_suppressions(${PROJECT_SOURCE_DIR})
  set(flexb_unity_alone
    # (none: every source joins its target's batches; add "path  # the clashing name (file)")
  )
  foreach(f IN LISTS flexb_unity_alone)
    if(NOT FLEXB_BUILD_TESTS AND f MATCHES "^(tests|verification)/")
      continue()  # not a source of this build (preset fuzz builds no tests)
    endif()
    get_filename_component(d ${PROJECT_SOURCE_DIR}/${f} DIRECTORY)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/${f} DIRECTORY ${d}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endforeach()
endif()
