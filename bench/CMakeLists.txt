# grasp bench: running planning configs over objects, the statistics, and their table, CSV,
# JSON and HTML page.
add_library(grasp_bench
  html.cc
  report.cc
  run.cc
  stats.cc
)
add_library(grasp::bench ALIAS grasp_bench)
target_include_directories(grasp_bench PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_bench PROPERTIES EXPORT_NAME bench)
target_link_libraries(grasp_bench PUBLIC grasp::io PRIVATE OpenMP::OpenMP_CXX)
