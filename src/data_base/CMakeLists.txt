flexb_module(NAME data_base SOURCES data_base.cpp nested.cpp nodes.cpp rotation.cpp
             USES element_matrices kinematic_parameters coordinate_transformation linear_algebra contracts)
