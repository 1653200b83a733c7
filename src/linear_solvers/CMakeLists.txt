flexb_module(NAME linear_solvers SOURCES linear_solvers.cpp USES linear_algebra contracts
             EXTERNAL Eigen3::Eigen)
