# The project's file formats and text values (nlohmann_json is part of the interface: documents
# are JSON values; yaml-cpp and HDF5 stay inside).
add_library(grasp_io
  acronym_file.cc
  contact_json.cc
  contacts_file.cc
  csv.cc
  database_records.cc
  document_reader.cc
  eval_batch.cc
  eval_json.cc
  file_names.cc
  gripper_check.cc
  gripper_yaml.cc
  html.cc
  input_file.cc
  threads.cc
  json.cc
  masses_file.cc
  mesh_list.cc
  object_loader.cc
  params_io.cc
  plan_config.cc
  plan_checks.cc
  plan_csv.cc
  plan_document.cc
  pose_file.cc
  scene_file.cc
  ply_writer.cc
  scores.cc
  staged_outputs.cc
  text_values.cc
  urdf.cc
  yaml.cc
)
add_library(grasp::io ALIAS grasp_io)
target_include_directories(grasp_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_io PROPERTIES EXPORT_NAME io)
target_link_libraries(grasp_io PUBLIC grasp::planner grasp::database nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp urdfdom::urdfdom_model OpenMP::OpenMP_CXX PkgConfig::GRASP_HDF5)
