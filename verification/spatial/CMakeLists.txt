# Verification of the spatial element assembled into a beam: the rotating cantilever against
# published rotating-beam frequencies, and the rigid-body loads of a spinning extruding beam;
# the rotating runs of Sec. 6.7 (their scenes' data, their App. C Table 1 rows, the quasi-static
# formulation of Fig. 6.11); the link of Sec. 6.7.1 and the spin-up of Kane, Ryan & Banerjee
# (1987) against an independent assumed-modes model (verify_rotating_modal.cpp).
flexb_test(NAME verify_spatial SOURCES verify_rotating_cantilever.cpp verify_rotating_runs.cpp
                           verify_rotating_modal.cpp
           USES element_matrices linear_solvers linear_algebra contracts data_base dynamic_equations
                time_integration invariants kinematic_parameters coordinate_transformation
                problem_definition verification_catalogue stability_analysis
           EXTERNAL tomlplusplus_compiled LABELS verification)
# The Table 1 rows are read from the catalogue's JSON that the fixture test verify_report
# (tests/flexb) writes with the flexb binary.
flexb_test_properties(RotatingRuns.TableOneRowsOfTheRotatingRuns FIXTURES_REQUIRED verify_report)
add_dependencies(verify_spatial flexb)
