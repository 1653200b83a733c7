flexb_module(NAME order_reduction SOURCES order_reduction.cpp
             USES linear_algebra linear_solvers dynamic_equations contracts)
