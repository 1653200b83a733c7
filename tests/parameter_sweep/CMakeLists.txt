# Driver test of the parameter sweep (src/parameter_sweep): grids, point scenes, the table,
# resume, threads; the MPI path through mpirun on the driver below (mpi_driver.cpp).
add_executable(sweep_mpi_driver mpi_driver.cpp)
target_link_libraries(sweep_mpi_driver PRIVATE flexb_parameter_sweep flexb-sweep-mpi-loader
                      flexb_warnings)
# tests/support: yuh_young_beam.hpp (toy_sweep.hpp's beam); the flexb_test programs have it already.
target_include_directories(sweep_mpi_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${PROJECT_SOURCE_DIR}/tests/support)

find_program(flexb_mpirun NAMES mpirun REQUIRED)  # openmpi-bin (tools/setup)
flexb_test(NAME test_parameter_sweep SOURCES test_parameter_sweep.cpp
           USES parameter_sweep problem_definition output contracts
           EXTERNAL flexb-sweep-mpi-loader)
target_compile_definitions(test_parameter_sweep PRIVATE
  FLEXB_MPIRUN="${flexb_mpirun}" FLEXB_SWEEP_MPI_DRIVER="$<TARGET_FILE:sweep_mpi_driver>"
  FLEXB_LSAN_MPI="${CMAKE_CURRENT_SOURCE_DIR}/lsan-mpi.supp")
add_dependencies(test_parameter_sweep sweep_mpi_driver)
