cmake_minimum_required(VERSION 3.21)
project(grasp VERSION 0.1.0 DESCRIPTION "Grasp evaluation by disturbance-force rejection"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASP_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(GRASP_BUILD_BENCHMARKS "Build the Google Benchmark suite (opt-in)" OFF)
set(GRASP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Read-only shared data (meshes, grippers) used by some tests and benchmarks")

# system libraries, all from Debian packages (scripts/install_deps.sh)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qhull REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(geometry)
add_subdirectory(evaluator)
add_subdirectory(planner)
add_subdirectory(database)
add_subdirectory(apps)

if(GRASP_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(GRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
