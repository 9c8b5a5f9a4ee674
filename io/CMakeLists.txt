add_library(grasp_io
  urdf.cc
)
add_library(grasp::io ALIAS grasp_io)
target_include_directories(grasp_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grasp_io PUBLIC grasp::planner PRIVATE urdfdom::urdfdom_model)
