flexb_test(NAME test_time_integration SOURCES test_time_integration.cpp test_radau.cpp
           USES time_integration linear_solvers)
# A separate executable: it links the allocation-counting operator new of tests/support.
flexb_test(NAME test_step_allocations SOURCES test_step_allocations.cpp
                ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
           USES time_integration dynamic_equations data_base kinematic_parameters)
flexb_test(NAME test_nested_runs SOURCES test_nested_runs.cpp test_sudden_load.cpp test_target.cpp
                test_band_storage.cpp
           USES time_integration dynamic_equations data_base kinematic_parameters linear_solvers
                contracts)
