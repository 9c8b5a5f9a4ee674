# Physics validation of planned grasps in MuJoCo (MuJoCo stays inside the .cc files).
add_library(grasp_validate
  further_pushes.cc
  grasp_trials.cc
  mjcf_scene.cc
  mjcf_surroundings.cc
  mujoco_model.cc
  settle.cc
  tabletop.cc
  validate.cc
)
add_library(grasp::validate ALIAS grasp_validate)
target_include_directories(grasp_validate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grasp_validate PUBLIC grasp::planner
                      PRIVATE mujoco::mujoco OpenMP::OpenMP_CXX)
