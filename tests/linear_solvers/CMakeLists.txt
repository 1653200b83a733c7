flexb_test(NAME test_linear_solvers SOURCES test_linear_solvers.cpp test_band_lu.cpp
           USES linear_solvers)
