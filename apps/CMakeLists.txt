add_executable(grasp
  main.cc
  eval_command.cc
  help_formatter.cc
  json_io.cc
  option_parsing.cc
  ply_writer.cc
  staged_outputs.cc
)
target_include_directories(grasp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(grasp PRIVATE GRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp PRIVATE grasp::evaluator nlohmann_json::nlohmann_json CLI11::CLI11
                      OpenMP::OpenMP_CXX)
set_target_properties(grasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
