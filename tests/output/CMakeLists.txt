flexb_test(NAME test_output SOURCES test_output.cpp USES output contracts)
