# Verification of the thesis's Chapter 4 runs (time integration, invariants, App. C Table 1).
flexb_test(NAME verify_integration SOURCES verify_chapter4.cpp
           USES verification_catalogue time_integration invariants data_base kinematic_parameters
                dynamic_equations rayleigh_damping stability_analysis linear_solvers
           EXTERNAL tomlplusplus_compiled LABELS verification)
