# What every module shares: number formatting, parameter field descriptors, invariant checks.
add_library(grasp_common
  assert.cc
  format.cc
  param_field.cc
)
add_library(grasp::common ALIAS grasp_common)
target_include_directories(grasp_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_common PROPERTIES EXPORT_NAME common)
target_link_libraries(grasp_common PUBLIC Eigen3::Eigen)
if(GRASP_ENABLE_ASSERTS)
  target_compile_definitions(grasp_common PUBLIC GRASP_ENABLE_ASSERTS)
endif()
