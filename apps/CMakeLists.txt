add_executable(grasp
  main.cc
)
target_link_libraries(grasp PRIVATE grasp::evaluator nlohmann_json::nlohmann_json CLI11::CLI11)
set_target_properties(grasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
