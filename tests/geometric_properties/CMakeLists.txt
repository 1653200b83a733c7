flexb_test(NAME test_geometric_properties SOURCES test_geometric_properties.cpp
           USES geometric_properties contracts)
