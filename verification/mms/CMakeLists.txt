# Verification by the method of manufactured solutions: the moving-domain PDE (2.5) with a
# chosen solution, its source and tip loads (docs/verification-mms.md).
flexb_test(NAME verify_mms SOURCES verify_mms.cpp
           USES dynamic_equations data_base kinematic_parameters time_integration linear_algebra
           LABELS verification)
