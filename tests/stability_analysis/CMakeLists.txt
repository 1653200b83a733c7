flexb_test(NAME test_stability_analysis SOURCES test_stability_analysis.cpp test_richardson.cpp
           USES stability_analysis)
flexb_test(NAME test_nested_stability SOURCES test_nested_stability.cpp
           USES stability_analysis dynamic_equations data_base)
flexb_test(NAME test_frozen_modes SOURCES test_frozen_modes.cpp
           USES stability_analysis dynamic_equations data_base kinematic_parameters
                coordinate_transformation element_matrices linear_algebra contracts)
