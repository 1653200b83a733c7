flexb_test(NAME test_invariants SOURCES test_invariants.cpp
           USES invariants dynamic_equations data_base kinematic_parameters linear_solvers)
