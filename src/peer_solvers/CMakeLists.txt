# The peer solvers (SUNDIALS CVODE and IDA) are built in when the top-level CMakeLists found
# SUNDIALS 6 (Debian libsundials-dev) with FLEXB_WITH_SUNDIALS=ON; otherwise the module is
# built without them (peer::available() is false).
# Static: a flexb linked against libsundials_cvode.so and libsundials_ida.so mapped and relocated
# both at every start, about 2 ms of CPU, though only `flexb accuracy --peers` calls them
# (NFR-CLI-1); statically only the objects the peer solvers call are linked in. Each of the two
# archives carries SUNDIALS's generic parts (the context, the serial N_Vector, the dense matrix
# and linear solver, the Newton solver): the linker takes each from the first archive that
# defines it. (The exported SUNDIALS::sunlinsoldense_static would pull in the shared dense
# matrix library, so it is not named.) Neither archive refers to MPI.
set(flexb_peer_libraries "")
if(FLEXB_HAVE_SUNDIALS)
  set(flexb_peer_libraries SUNDIALS::cvode_static SUNDIALS::ida_static)
endif()
flexb_module(NAME peer_solvers SOURCES peer_solvers.cpp
             USES dynamic_equations linear_solvers linear_algebra contracts
             EXTERNAL ${flexb_peer_libraries})
if(FLEXB_HAVE_SUNDIALS)
  target_compile_definitions(flexb_peer_solvers PRIVATE FLEXB_HAVE_SUNDIALS=1)
endif()
