flexb_test(NAME test_payload_properties SOURCES test_payload_properties.cpp
           USES payload_properties contracts)
