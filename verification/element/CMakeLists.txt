# Verification of the planar element and the assembled system: natural frequencies against
# exact values, static tip load, tip supports, assembled time derivatives.
flexb_test(NAME verify_element SOURCES verify_frequencies.cpp verify_static_and_derivatives.cpp
           USES dynamic_equations data_base linear_solvers verification_catalogue EXTERNAL Boost::headers
           LABELS verification)
