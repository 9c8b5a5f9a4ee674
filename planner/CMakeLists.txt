add_library(grasp_planner
  antipodal_sampler.cc
  contact_placement.cc
  contact_patch.cc
  pad_patch.cc
  contact_set_sampler.cc
  grasp_candidate.cc
  grasp_collision.cc
  kinematic_collision.cc
  kinematic_motion.cc
  kinematic_sampler.cc
  multi_finger_sampler.cc
  plan.cc
  plan_params.cc
  pose_grasps.cc
  robust_score.cc
  planner_model.cc
  pose_distance.cc
  random.cc
  ray_caster.cc
  shape_collision.cc
  surface_sampler.cc
)
add_library(grasp::planner ALIAS grasp_planner)
target_include_directories(grasp_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_planner PROPERTIES EXPORT_NAME planner)
target_link_libraries(grasp_planner PUBLIC grasp::gripper PRIVATE fcl embree OpenMP::OpenMP_CXX)
