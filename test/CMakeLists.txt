find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: ompl_semantic_add_test(NAME SOURCE LIBS...)
function(ompl_semantic_add_test name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
    target_compile_definitions(${name} PRIVATE
        OMPL_SEMANTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OMPL_SEMANTIC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
        OMPL_SEMANTIC_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB _test_subdirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_test_subdirs})
    if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
        add_subdirectory(${_dir})
    endif()
endforeach()
