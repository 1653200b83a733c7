flexb_module(NAME work_precision SOURCES work_precision.cpp
             USES time_integration peer_solvers dynamic_equations data_base output linear_algebra contracts)
