flexb_test(NAME test_peer_solvers SOURCES test_peer_solvers.cpp
           USES peer_solvers dynamic_equations linear_algebra contracts)
