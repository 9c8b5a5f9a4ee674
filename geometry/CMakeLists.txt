add_library(grasp_geometry
  assimp_import.cc
  convex_hull.cc
  mass_properties.cc
  mesh_check.cc
  mesh_edges.cc
  mesh_cleaning.cc
  mesh_file_text.cc
  mesh_header_check.cc
  mesh_io.cc
  mesh_orientation.cc
  off_reader.cc
  ply_reader.cc
  shapes.cc
  sphere_directions.cc
  vertex_cones.cc
)
add_library(grasp::geometry ALIAS grasp_geometry)
target_include_directories(grasp_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_geometry PROPERTIES EXPORT_NAME geometry)
target_link_libraries(grasp_geometry PUBLIC grasp::common PRIVATE Qhull::qhull_r assimp::assimp)
