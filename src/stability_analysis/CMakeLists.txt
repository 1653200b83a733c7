flexb_module(NAME stability_analysis SOURCES stability_analysis.cpp families.cpp frozen_modes.cpp
             richardson.cpp
             USES order_reduction dynamic_equations data_base element_matrices coordinate_transformation linear_solvers
                  linear_algebra contracts)
