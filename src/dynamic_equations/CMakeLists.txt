flexb_module(NAME dynamic_equations USES linear_algebra contracts)
