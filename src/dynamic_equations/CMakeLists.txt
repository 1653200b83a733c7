flexb_module(NAME dynamic_equations SOURCES beam_system.cpp mode_shapes.cpp static_shape.cpp loads.cpp spatial_system.cpp
             USES data_base element_matrices coordinate_transformation rayleigh_damping linear_solvers linear_algebra contracts)
