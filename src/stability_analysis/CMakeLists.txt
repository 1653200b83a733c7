flexb_module(NAME stability_analysis SOURCES stability_analysis.cpp families.cpp richardson.cpp
             USES order_reduction dynamic_equations data_base element_matrices linear_solvers
                  linear_algebra contracts)
