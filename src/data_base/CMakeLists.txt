flexb_module(NAME data_base SOURCES data_base.cpp USES element_matrices linear_algebra contracts)
