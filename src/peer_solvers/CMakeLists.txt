# The peer solvers (SUNDIALS CVODE and IDA) are built in when the top-level CMakeLists found
# SUNDIALS 6 (Debian libsundials-dev) with FLEXB_WITH_SUNDIALS=ON; otherwise the module is
# built without them (peer::available() is false).
set(flexb_peer_libraries "")
if(FLEXB_HAVE_SUNDIALS)
  set(flexb_peer_libraries SUNDIALS::cvode_shared SUNDIALS::ida_shared
      SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
endif()
flexb_module(NAME peer_solvers SOURCES peer_solvers.cpp
             USES dynamic_equations linear_solvers linear_algebra contracts
             EXTERNAL ${flexb_peer_libraries})
if(FLEXB_HAVE_SUNDIALS)
  target_compile_definitions(flexb_peer_solvers PRIVATE FLEXB_HAVE_SUNDIALS=1)
endif()
