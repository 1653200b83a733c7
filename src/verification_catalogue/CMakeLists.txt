# The uses of this module grow as the analyses arrive (element matrices, stability, integration).
flexb_module(NAME verification_catalogue
             SOURCES check.cpp chapter3.cpp chapter4.cpp chapter5.cpp
             USES stability_analysis dynamic_equations data_base rayleigh_damping linear_solvers contracts
             EXTERNAL Boost::headers)
