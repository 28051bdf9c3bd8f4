# A downstream project: uses an installed ompl_semantic through its CMake package.
cmake_minimum_required(VERSION 3.16)
project(ompl_semantic_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ompl_semantic CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_semantic::ompl_semantic)
