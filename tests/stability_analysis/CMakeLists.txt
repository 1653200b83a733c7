flexb_test(NAME test_stability_analysis SOURCES test_stability_analysis.cpp test_richardson.cpp
           USES stability_analysis)
flexb_test(NAME test_nested_stability SOURCES test_nested_stability.cpp
           USES stability_analysis dynamic_equations data_base)
