# A project using an installed grasp through find_package (the install_consumer test).
cmake_minimum_required(VERSION 3.21)
project(grasp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(grasp 0.1 CONFIG REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE grasp::evaluator grasp::planner)
