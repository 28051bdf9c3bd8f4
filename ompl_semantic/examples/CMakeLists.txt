# The README's C++ examples, as a downstream project builds them: against an installed ompl_semantic.
#   cmake -S ompl_semantic/examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
# test/consumer builds and runs them on the paper's scenes.
cmake_minimum_required(VERSION 3.16)
project(ompl_semantic_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ompl_semantic CONFIG REQUIRED)
foreach(example plan_action benchmark_strategies drop_in_funnel)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE ompl_semantic::ompl_semantic)
endforeach()
