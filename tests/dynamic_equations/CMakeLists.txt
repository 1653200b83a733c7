flexb_test(NAME test_dynamic_equations SOURCES test_dynamic_equations.cpp test_mode_shapes.cpp
           USES dynamic_equations data_base rayleigh_damping linear_solvers)
# A separate executable: it links the allocation-counting operator new of tests/support.
flexb_test(NAME test_assembly_allocations SOURCES test_assembly_allocations.cpp
                ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
           USES dynamic_equations data_base kinematic_parameters)
flexb_test(NAME test_nested SOURCES test_nested.cpp USES dynamic_equations data_base)
flexb_test(NAME test_loads SOURCES test_loads.cpp test_distributed_load.cpp
           USES dynamic_equations data_base time_integration kinematic_parameters linear_solvers)
flexb_test(NAME test_rotation SOURCES test_rotation.cpp
           USES dynamic_equations data_base coordinate_transformation kinematic_parameters
                linear_solvers)
flexb_test(NAME test_spatial_system SOURCES test_spatial_system.cpp
           USES dynamic_equations data_base coordinate_transformation kinematic_parameters
                time_integration linear_solvers)
