flexb_test(NAME test_material_properties SOURCES test_material_properties.cpp
           USES material_properties contracts)
