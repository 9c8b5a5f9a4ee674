# The command-line front end: main, the command runner, and one file per command that maps
# options to library calls. Everything but main.cc is a library so that tests can link it.
add_library(grasp_apps STATIC
  bench_command.cc
  cli_errors.cc
  cli_params.cc
  command_runner.cc
  db_build_command.cc
  db_command.cc
  eval_command.cc
  eval_poses.cc
  gripper_command.cc
  help_formatter.cc
  help_markdown.cc
  interrupt.cc
  plan_command.cc
  report_command.cc
  scene_command.cc
  validate_command.cc
)
add_library(grasp::apps ALIAS grasp_apps)
target_include_directories(grasp_apps PUBLIC ${PROJECT_SOURCE_DIR})
# the headers include CLI11 (cli_params.h, help_formatter.h)
target_link_libraries(grasp_apps PUBLIC grasp::report grasp::bench grasp::validate grasp::batch
                      CLI11::CLI11
                      PRIVATE OpenMP::OpenMP_CXX)
# the commands write the version into their outputs
target_compile_definitions(grasp_apps PRIVATE GRASP_VERSION="${PROJECT_VERSION}")

add_executable(grasp main.cc)
# main.cc prints the version for --version
target_compile_definitions(grasp PRIVATE GRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp PRIVATE grasp::apps)
set_target_properties(grasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
