# The uses of this module grow as the analyses arrive (element matrices, stability, integration).
flexb_module(NAME verification_catalogue
             SOURCES check.cpp chapter3.cpp chapter4.cpp chapter5.cpp beam_runs.cpp
             USES stability_analysis time_integration invariants dynamic_equations data_base
                  kinematic_parameters rayleigh_damping linear_solvers contracts
             EXTERNAL Boost::headers)
