# toml++ compiled into flexb: toml_implementation.cpp compiles its implementation
# (TOML_IMPLEMENTATION), every user of the target sees the declarations only (TOML_HEADER_ONLY=0).
# Under GCC it compiles without the sanitizers and gcov of the instrumented build (preset check),
# as the shared library it replaces was built: toml++'s code is no code of flexb (gcovr leaves
# /usr/ out anyway), and instrumented it cost 19.6 CPU s of the CI build instead of 8.7 (measured
# on the loaded test machine). The fuzz build (clang) keeps its instrumentation: the fuzzer's
# coverage of the parser guides it.
add_library(tomlplusplus_compiled STATIC toml_implementation.cpp)
get_target_property(flexb_toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(tomlplusplus_compiled SYSTEM PUBLIC ${flexb_toml_include})
target_compile_definitions(tomlplusplus_compiled PUBLIC TOML_HEADER_ONLY=0)
target_compile_options(tomlplusplus_compiled PRIVATE
  "$<$<CXX_COMPILER_ID:GNU>:-fno-sanitize=all;-fno-profile-arcs;-fno-test-coverage>")

flexb_module(NAME problem_definition
             SOURCES scene.cpp reader.cpp read_beam.cpp read_axial.cpp read_time.cpp read_stability.cpp
                     read_tip.cpp read_envelope.cpp read_rotation.cpp read_load.cpp overrides.cpp resolve.cpp units.cpp
                     write.cpp model.cpp check_model.cpp
             USES data_base dynamic_equations rayleigh_damping linear_algebra coordinate_transformation material_properties geometric_properties payload_properties kinematic_parameters
                  contracts
             EXTERNAL tomlplusplus_compiled)

# libFuzzer target of the scene reader (preset fuzz, clang): tools/check stage 5 runs it.
if(FLEXB_BUILD_FUZZ)
  add_executable(fuzz_scene_reader fuzz_scene_reader.cpp)
  target_link_libraries(fuzz_scene_reader PRIVATE flexb_problem_definition flexb_warnings)
  target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
