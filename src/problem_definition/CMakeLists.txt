flexb_module(NAME problem_definition
             SOURCES scene.cpp resolve.cpp write.cpp model.cpp
             USES data_base material_properties geometric_properties payload_properties kinematic_parameters
                  contracts
             EXTERNAL tomlplusplus::tomlplusplus)

# libFuzzer target of the scene reader (preset fuzz, clang): tools/check stage 5 runs it.
if(FLEXB_BUILD_FUZZ)
  add_executable(fuzz_scene_reader fuzz_scene_reader.cpp)
  target_link_libraries(fuzz_scene_reader PRIVATE flexb_problem_definition flexb_warnings)
  target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
