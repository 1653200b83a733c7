flexb_test(NAME test_time_integration SOURCES test_time_integration.cpp
           USES time_integration linear_solvers)
# A separate executable: it replaces the global operator new to count allocations.
flexb_test(NAME test_step_allocations SOURCES test_step_allocations.cpp
           USES time_integration dynamic_equations data_base kinematic_parameters)
