flexb_module(NAME invariants SOURCES invariants.cpp
             USES element_matrices data_base linear_algebra contracts)
