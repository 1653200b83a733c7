flexb_test(NAME test_stability_tables SOURCES test_chapter5_tables.cpp
           USES verification_catalogue stability_analysis)
flexb_test(NAME test_stability_hard_cases SOURCES test_hard_cases.cpp beam_cases.cpp
           USES stability_analysis dynamic_equations data_base verification_catalogue)
flexb_test(NAME test_stability_convergence SOURCES test_convergence.cpp beam_cases.cpp
           USES stability_analysis dynamic_equations data_base verification_catalogue)
flexb_test(NAME test_cantilever_pipe_exact SOURCES test_cantilever_exact.cpp
           USES stability_analysis linear_solvers)
