# Tests of the flexb command: the real binary as a subprocess (gcov records its coverage too,
# same build tree), and the shared analysis options (src/flexb/command.cpp) in-process. Every
# test file here uses the one support header flexb_runner.hpp (run the binary, edit a shipped
# scene, read CSV and JSON without std::regex).
flexb_test(NAME test_flexb SOURCES test_flexb.cpp test_scene_check.cpp test_modes.cpp ${PROJECT_SOURCE_DIR}/src/flexb/command.cpp
           USES output problem_definition EXTERNAL CLI11::CLI11 flexb-commit-header)
target_compile_definitions(test_flexb PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>"
                           FLEXB_VERSION="${PROJECT_VERSION}")
add_dependencies(test_flexb flexb)
# The whole catalogue runs once (minutes under ASan), in the fixture test verify_report; CTest
# starts a fixture's setup first and the tests that need its output wait (verify_report.cmake).
add_test(NAME verify_report
         COMMAND ${CMAKE_COMMAND} -DFLEXB_EXE=$<TARGET_FILE:flexb>
                 -DDIR=${PROJECT_BINARY_DIR}/verify-report -P ${CMAKE_CURRENT_SOURCE_DIR}/verify_report.cmake)
# COST: the longest test of a run (the whole catalogue), started first, as its readers wait for it.
set_tests_properties(verify_report PROPERTIES FIXTURES_SETUP verify_report TIMEOUT 900 COST 60)
flexb_test_properties(FlexbCommand.VerifyWritesTheReport FIXTURES_REQUIRED verify_report)

# flexb stability: the real binary on shipped Chapter 5 scenes (few elements: seconds).
flexb_test(NAME test_stability SOURCES test_stability.cpp USES contracts)
target_compile_definitions(test_stability PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_stability flexb)

# flexb run (tests/flexb/test_run.cpp): the binary on short copies of the shipped scenes, and
# the scene keys of [time] in-process.
flexb_test(NAME test_run SOURCES test_run.cpp test_rotation_commands.cpp test_spatial_run.cpp
           USES problem_definition time_integration dynamic_equations linear_algebra)
target_compile_definitions(test_run PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_run flexb)

# flexb accuracy (the work-precision study) through the real binary.
flexb_test(NAME test_accuracy SOURCES test_accuracy.cpp USES contracts)
target_compile_definitions(test_accuracy PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>"
                           FLEXB_PEERS_BUILT=$<IF:$<BOOL:${FLEXB_HAVE_SUNDIALS}>,1,0>)
add_dependencies(test_accuracy flexb)

# flexb sweep through the real binary, threads and MPI (mpirun from tests/parameter_sweep).
flexb_test(NAME test_sweep SOURCES test_sweep.cpp USES contracts)
find_program(flexb_mpirun_cli NAMES mpirun REQUIRED)  # openmpi-bin (tools/setup)
target_compile_definitions(test_sweep PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>"
  FLEXB_MPIRUN="${flexb_mpirun_cli}"
  FLEXB_LSAN_MPI="${PROJECT_SOURCE_DIR}/tests/parameter_sweep/lsan-mpi.supp")
target_include_directories(test_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests/parameter_sweep)
add_dependencies(test_sweep flexb)

flexb_test(NAME test_nested_commands SOURCES test_nested_commands.cpp USES contracts)
target_compile_definitions(test_nested_commands PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_nested_commands flexb)
