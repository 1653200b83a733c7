flexb_test(NAME test_kinematic_parameters SOURCES test_kinematic_parameters.cpp
           USES kinematic_parameters contracts)
