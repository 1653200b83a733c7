# The verification catalogue uses the analyses whose values it compares with the thesis's.
flexb_module(NAME verification_catalogue
             SOURCES check.cpp chapter3.cpp chapter4.cpp chapter5.cpp chapter6.cpp nested.cpp beam_runs.cpp hard.cpp
             USES stability_analysis time_integration invariants dynamic_equations data_base
                  coordinate_transformation
                  kinematic_parameters rayleigh_damping linear_solvers linear_algebra contracts
             EXTERNAL Boost::headers)
