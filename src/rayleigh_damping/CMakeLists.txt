flexb_module(NAME rayleigh_damping SOURCES rayleigh_damping.cpp USES contracts)
