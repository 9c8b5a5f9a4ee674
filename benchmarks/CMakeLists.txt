# Opt-in: cmake -S . -B build -DGRASP_BUILD_BENCHMARKS=ON && cmake --build build -j2 --target grasp_benchmarks
add_executable(grasp_benchmarks
  evaluator_benchmark.cc
  hull_benchmark.cc
  mesh_load_benchmark.cc
  mesh_size_benchmark.cc
  planner_benchmark.cc
  qhull_benchmark.cc
)
target_include_directories(grasp_benchmarks PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(grasp_benchmarks PRIVATE grasp::evaluator grasp::io grasp::planner Qhull::qhull_r
                      benchmark::benchmark benchmark::benchmark_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(grasp_benchmarks PRIVATE GRASP_SHARED_DIR="${GRASP_SHARED_DIR}"
                           GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
