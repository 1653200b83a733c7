flexb_module(NAME payload_properties SOURCES payload_properties.cpp USES contracts)
