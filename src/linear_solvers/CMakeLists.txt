# LAPACKE (Debian liblapacke-dev): the banded LU of StepSolver (step_solver.cpp).
# Start-up (NFR-CLI-1): the LAPACK stack is linked statically when its archives are there
# (liblapacke-dev, liblapack-dev and libblas-dev ship them; libgfortran.a and libquadmath.a come
# with gfortran-12 and libgcc-12-dev, which libopenmpi-dev pulls in), so that the dynamic loader
# maps and relocates none of liblapacke, liblapack, libblas, libtmglib, libgfortran and
# libquadmath at each start of flexb; only the routines called (dgbtrf, dgbtrs, dsbgv, dgesvd
# and what they call) are linked in. Otherwise the shared liblapacke.
find_library(FLEXB_LAPACKE_STATIC liblapacke.a)
find_library(FLEXB_LAPACK_STATIC liblapack.a)
find_library(FLEXB_BLAS_STATIC libblas.a)
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a
                OUTPUT_VARIABLE FLEXB_GFORTRAN_STATIC OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libquadmath.a
                OUTPUT_VARIABLE FLEXB_QUADMATH_STATIC OUTPUT_STRIP_TRAILING_WHITESPACE)
if(FLEXB_LAPACKE_STATIC AND FLEXB_LAPACK_STATIC AND FLEXB_BLAS_STATIC
   AND IS_ABSOLUTE "${FLEXB_GFORTRAN_STATIC}" AND IS_ABSOLUTE "${FLEXB_QUADMATH_STATIC}")
  set(flexb_lapack ${FLEXB_LAPACKE_STATIC} ${FLEXB_LAPACK_STATIC} ${FLEXB_BLAS_STATIC}
      ${FLEXB_GFORTRAN_STATIC} ${FLEXB_QUADMATH_STATIC} m)
else()
  find_library(FLEXB_LAPACKE_LIBRARY lapacke REQUIRED)
  set(flexb_lapack ${FLEXB_LAPACKE_LIBRARY})
endif()
flexb_module(NAME linear_solvers SOURCES linear_solvers.cpp near_eigen.cpp step_solver.cpp
             USES linear_algebra contracts EXTERNAL Eigen3::Eigen "${flexb_lapack}")
