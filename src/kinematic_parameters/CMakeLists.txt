flexb_module(NAME kinematic_parameters SOURCES kinematic_parameters.cpp USES contracts
             EXTERNAL Boost::headers)
