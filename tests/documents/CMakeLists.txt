# Tests of the project's documents and gates: the uses-relation of module-guide/MG.md against the
# build (tools/check-uses), and a driver test showing that each document checker can fail.
flexb_test(NAME test_documents SOURCES test_documents.cpp USES verification_catalogue)
target_compile_definitions(test_documents PRIVATE FLEXB_PYTHON="${Python3_EXECUTABLE}")

# The module guide's uses table must equal the USES lists of src/*/CMakeLists.txt and be acyclic.
add_test(NAME uses_relation
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-uses ${PROJECT_SOURCE_DIR})
