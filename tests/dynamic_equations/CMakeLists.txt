flexb_test(NAME test_dynamic_equations SOURCES test_dynamic_equations.cpp
           USES dynamic_equations data_base rayleigh_damping linear_solvers)
# A separate executable: it replaces the global operator new to count allocations.
flexb_test(NAME test_assembly_allocations SOURCES test_assembly_allocations.cpp
           USES dynamic_equations data_base)
