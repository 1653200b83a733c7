flexb_module(NAME data_base SOURCES data_base.cpp
             USES element_matrices kinematic_parameters linear_algebra contracts)
