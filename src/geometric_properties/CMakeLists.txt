flexb_module(NAME geometric_properties SOURCES geometric_properties.cpp USES contracts)
