# flexb — dynamics and stability of flexible extendible beams (after Stylianou 1993).
# Each module under src/<module>/ is one static library flexb_<module>; its CMakeLists
# declares the modules it USES, so the uses-relation of module-guide/ is checked by the linker.
cmake_minimum_required(VERSION 3.25)
project(flexb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLEXB_BUILD_TESTS "Build the unit, module and verification tests" ON)
option(FLEXB_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(FLEXB_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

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
endif()

if(FLEXB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
