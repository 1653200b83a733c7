flexb_module(NAME material_properties SOURCES material_properties.cpp USES contracts)
