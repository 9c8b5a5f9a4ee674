# everything but main.cc, so that the unit tests can link it
add_library(grasp_apps STATIC
  bench_command.cc
  bench_html.cc
  bench_report.cc
  bench_stats.cc
  command_runner.cc
  db_build.cc
  db_command.cc
  eval_command.cc
  evaluator_options.cc
  gripper_config.cc
  help_formatter.cc
  html.cc
  json_io.cc
  mesh_list.cc
  option_parsing.cc
  plan_command.cc
  plan_options.cc
  plan_output.cc
  ply_writer.cc
  report.cc
  report_assets.cc
  report_command.cc
  staged_outputs.cc
)
add_library(grasp::apps ALIAS grasp_apps)
target_include_directories(grasp_apps PUBLIC ${PROJECT_SOURCE_DIR})
# the headers include CLI11 (help_formatter.h, eval_command.h) and nlohmann_json (json_io.h)
target_link_libraries(grasp_apps PUBLIC grasp::planner grasp::database nlohmann_json::nlohmann_json CLI11::CLI11
                      PRIVATE OpenMP::OpenMP_CXX yaml-cpp)
# eval_command.cc, plan_command.cc and bench_command.cc write the version into the results
target_compile_definitions(grasp_apps PRIVATE GRASP_VERSION="${PROJECT_VERSION}")

add_executable(grasp main.cc)
# main.cc prints the version for --version
target_compile_definitions(grasp PRIVATE GRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp PRIVATE grasp::apps)
set_target_properties(grasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
