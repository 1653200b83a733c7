# Tests of the flexb command: the real binary as a subprocess (gcov records its coverage too,
# same build tree), and the shared analysis options (src/flexb/command.cpp) in-process.
flexb_test(NAME test_flexb SOURCES test_flexb.cpp ${PROJECT_SOURCE_DIR}/src/flexb/command.cpp
           USES output problem_definition EXTERNAL CLI11::CLI11 flexb-commit-header)
target_compile_definitions(test_flexb PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>"
                           FLEXB_VERSION="${PROJECT_VERSION}")
add_dependencies(test_flexb flexb)

# flexb stability: the real binary on shipped Chapter 5 scenes (few elements: seconds).
flexb_test(NAME test_stability SOURCES test_stability.cpp USES contracts)
target_compile_definitions(test_stability PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_stability flexb)

# flexb run (tests/flexb/test_run.cpp): the binary on short copies of the shipped scenes, and
# the scene keys of [time] in-process.
flexb_test(NAME test_run SOURCES test_run.cpp
           USES problem_definition time_integration dynamic_equations linear_algebra)
target_compile_definitions(test_run PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_run flexb)

# flexb accuracy (the work-precision study) through the real binary.
flexb_test(NAME test_accuracy SOURCES test_accuracy.cpp USES contracts)
target_compile_definitions(test_accuracy PRIVATE FLEXB_EXE="$<TARGET_FILE:flexb>")
add_dependencies(test_accuracy flexb)
