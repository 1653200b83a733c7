flexb_test(NAME test_contracts SOURCES test_contracts.cpp USES contracts)
