flexb_test(NAME test_order_reduction SOURCES test_order_reduction.cpp
           USES order_reduction linear_solvers)
