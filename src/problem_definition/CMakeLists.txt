flexb_module(NAME problem_definition
             SOURCES scene.cpp reader.cpp read_beam.cpp read_axial.cpp read_time.cpp read_stability.cpp
                     read_tip.cpp read_envelope.cpp read_rotation.cpp read_load.cpp overrides.cpp resolve.cpp units.cpp
                     write.cpp model.cpp check_model.cpp
             USES data_base dynamic_equations rayleigh_damping linear_algebra coordinate_transformation material_properties geometric_properties payload_properties kinematic_parameters
                  contracts
             EXTERNAL tomlplusplus::tomlplusplus)

# libFuzzer target of the scene reader (preset fuzz, clang): tools/check stage 5 runs it.
if(FLEXB_BUILD_FUZZ)
  add_executable(fuzz_scene_reader fuzz_scene_reader.cpp)
  target_link_libraries(fuzz_scene_reader PRIVATE flexb_problem_definition flexb_warnings)
  target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
