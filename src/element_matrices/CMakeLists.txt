flexb_module(NAME element_matrices SOURCES element_matrices.cpp USES linear_algebra contracts)
