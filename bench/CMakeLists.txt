# Google Benchmark programs (release preset). Each BENCHMARK is traced to an NFR requirement.
add_executable(bench_element bench_element.cpp)
target_link_libraries(bench_element PRIVATE flexb_dynamic_equations flexb_data_base
                      flexb_element_matrices benchmark::benchmark_main flexb_warnings)

add_executable(bench_integration bench_integration.cpp)
target_link_libraries(bench_integration PRIVATE flexb_verification_catalogue flexb_time_integration
                      flexb_invariants benchmark::benchmark_main flexb_warnings)

add_executable(bench_stability bench_stability.cpp)
target_link_libraries(bench_stability PRIVATE flexb_stability_analysis flexb_dynamic_equations
                      flexb_data_base benchmark::benchmark_main flexb_warnings)

add_executable(bench_nested bench_nested.cpp)
target_link_libraries(bench_nested PRIVATE flexb_time_integration flexb_dynamic_equations
                      flexb_data_base flexb_kinematic_parameters flexb_linear_solvers
                      benchmark::benchmark_main flexb_warnings)
add_executable(bench_spatial bench_spatial.cpp)
target_link_libraries(bench_spatial PRIVATE flexb_element_matrices flexb_dynamic_equations
                      flexb_data_base flexb_kinematic_parameters flexb_coordinate_transformation
                      flexb_time_integration benchmark::benchmark_main flexb_warnings)
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE flexb_parameter_sweep flexb-sweep-mpi-loader
                      flexb_stability_analysis
                      flexb_dynamic_equations flexb_data_base benchmark::benchmark_main flexb_warnings)
target_compile_definitions(bench_sweep PRIVATE FLEXB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_output bench_output.cpp)
target_link_libraries(bench_output PRIVATE flexb_output benchmark::benchmark_main flexb_warnings)
add_executable(bench_startup bench_startup.cpp)
target_link_libraries(bench_startup PRIVATE benchmark::benchmark_main flexb_warnings)
target_compile_definitions(bench_startup PRIVATE FLEXB_BINARY="$<TARGET_FILE:flexb>")
add_dependencies(bench_startup flexb)
# The sweep's scaling on threads and MPI ranks: whole `flexb sweep` processes (NFR-SWEEP-2).
add_executable(bench_sweep_scaling bench_sweep_scaling.cpp)
target_link_libraries(bench_sweep_scaling PRIVATE benchmark::benchmark_main flexb_warnings)
target_compile_definitions(bench_sweep_scaling PRIVATE FLEXB_BINARY="$<TARGET_FILE:flexb>"
                           FLEXB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEXB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(bench_sweep_scaling flexb)
