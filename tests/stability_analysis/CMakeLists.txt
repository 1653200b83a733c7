flexb_test(NAME test_stability_analysis SOURCES test_stability_analysis.cpp
           USES stability_analysis)
