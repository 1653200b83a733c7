# The parameter sweep: grids of scene parameters on threads (the standard library's) and
# processes (Open MPI: Debian libopenmpi-dev, openmpi-bin, tools/setup).
find_package(Threads REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only (the C++ bindings are deprecated)
find_package(MPI REQUIRED COMPONENTS CXX)
flexb_module(NAME parameter_sweep
             SOURCES grid.cpp points.cpp run.cpp threads.cpp plugin.cpp map.cpp
             USES problem_definition output contracts)
target_link_libraries(flexb_parameter_sweep PRIVATE Threads::Threads ${CMAKE_DL_LIBS})

# The MPI engine (mpi.cpp) is a plugin, opened with dlopen() by plugin.cpp only when a sweep runs
# under an MPI launcher: a flexb linked against libmpi mapped and relocated Open MPI's libraries
# (libmpi, open-rte, open-pal, hwloc, libevent, …) at every start, about 3 ms of CPU (NFR-CLI-1).
# MPI is the plugin's secret: nothing else links it or sees its headers. The plugin is found
# after `cmake --install` in <prefix>/lib/flexb/ (beside the installed bin/flexb), else in the
# build tree (the tests).
add_library(flexb_sweep_mpi MODULE mpi.cpp)
target_include_directories(flexb_sweep_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flexb_sweep_mpi PRIVATE MPI::MPI_CXX flexb_warnings)
install(TARGETS flexb_sweep_mpi LIBRARY DESTINATION lib/flexb)
target_compile_definitions(flexb_parameter_sweep PRIVATE
  FLEXB_SWEEP_MPI_FILE_NAME="$<TARGET_FILE_NAME:flexb_sweep_mpi>"
  FLEXB_SWEEP_MPI_BUILD_PATH="$<TARGET_FILE:flexb_sweep_mpi>")
# Every program that runs a sweep links this library: building it builds the plugin.
add_dependencies(flexb_parameter_sweep flexb_sweep_mpi)
