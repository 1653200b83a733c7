flexb_module(NAME stability_analysis SOURCES stability_analysis.cpp
             USES order_reduction linear_algebra linear_solvers dynamic_equations contracts)
