flexb_test(NAME test_time_integration SOURCES test_time_integration.cpp
           USES time_integration linear_solvers)
