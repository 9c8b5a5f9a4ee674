# libFuzzer targets (clang): one binary per input kind, each feeding bytes to what the commands
# read (fuzz_targets.h). Built with -DGRASP_BUILD_FUZZERS=ON; scripts/check_sanitizers.sh runs
# them for a bounded time on the seed corpora.
add_library(grasp_fuzz_targets STATIC fuzz_targets.cc)
target_include_directories(grasp_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(grasp_fuzz_targets PUBLIC grasp::io grasp::validate)

set(GRASP_FUZZ_TARGETS mesh_obj mesh_stl mesh_ply mesh_off contacts gripper_yaml urdf plan_config
                       plan_document masses)
foreach(target ${GRASP_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzzer.cc)
  target_compile_definitions(fuzz_${target} PRIVATE GRASP_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE grasp_fuzz_targets)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
