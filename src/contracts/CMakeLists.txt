flexb_module(NAME contracts SOURCES contracts.cpp)
