# The parameter sweep: grids of scene parameters on threads (the standard library's) and
# processes (Open MPI: Debian libopenmpi-dev, openmpi-bin, tools/setup).
find_package(Threads REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only (the C++ bindings are deprecated)
find_package(MPI REQUIRED COMPONENTS CXX)
flexb_module(NAME parameter_sweep
             SOURCES grid.cpp points.cpp run.cpp threads.cpp map.cpp
             USES problem_definition output contracts)
target_link_libraries(flexb_parameter_sweep PRIVATE Threads::Threads)

# How run gets the MPI engine (detail::load_mpi_engine, mpi_engine_paths): every program that
# links flexb_parameter_sweep links one of these two object libraries as well (objects, not an
# archive: they define what the archive's run.cpp needs, whatever the order of the link line).
# - flexb-sweep-mpi-loader (plugin.cpp): dlopen() of the plugin below (flexb-mpi, the tests'
#   drivers, bench_sweep);
# - flexb-sweep-no-engine (no_engine.cpp): none (the static flexb, NFR-CLI-1: a static program
#   must not call dlopen; it hands a sweep under a launcher to flexb-mpi, src/flexb/mpi_hand_off.cpp).
add_library(flexb-sweep-mpi-loader OBJECT plugin.cpp)
target_link_libraries(flexb-sweep-mpi-loader PRIVATE flexb_parameter_sweep flexb_warnings PUBLIC ${CMAKE_DL_LIBS})
add_library(flexb-sweep-no-engine OBJECT no_engine.cpp)
target_link_libraries(flexb-sweep-no-engine PRIVATE flexb_parameter_sweep flexb_warnings)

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
target_compile_definitions(flexb-sweep-mpi-loader PRIVATE
  FLEXB_SWEEP_MPI_FILE_NAME="$<TARGET_FILE_NAME:flexb_sweep_mpi>"
  FLEXB_SWEEP_MPI_BUILD_PATH="$<TARGET_FILE:flexb_sweep_mpi>")
# Every program of the sweep links this library: building it builds the plugin (a dependency of
# the object library flexb-sweep-mpi-loader would not reach the programs that link its objects).
add_dependencies(flexb_parameter_sweep flexb_sweep_mpi)
