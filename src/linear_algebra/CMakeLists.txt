flexb_module(NAME linear_algebra SOURCES linear_algebra.cpp USES contracts EXTERNAL Eigen3::Eigen)
