flexb_test(NAME test_data_base SOURCES test_data_base.cpp USES data_base)
