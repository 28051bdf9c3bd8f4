cmake_minimum_required(VERSION 3.16)
project(ompl_semantic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(OMPL_SEMANTIC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMPL_SEMANTIC_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(OMPL_SEMANTIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_SEMANTIC_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(OMPL_SEMANTIC_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OmplSemanticDependencies)

add_subdirectory(ontology_rules)
add_subdirectory(samplers)
add_subdirectory(ompl_semantic)

if(OMPL_SEMANTIC_BUILD_TESTS)
    enable_testing()
    add_subdirectory(test)
endif()

# --- install and export ------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
set(OMPL_SEMANTIC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_semantic)
install(EXPORT ompl_semanticTargets NAMESPACE ompl_semantic:: DESTINATION ${OMPL_SEMANTIC_CMAKE_DIR})
configure_package_config_file(cmake/ompl_semanticConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ompl_semanticConfig.cmake INSTALL_DESTINATION ${OMPL_SEMANTIC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_semanticConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_semanticConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/ompl_semanticConfigVersion.cmake
    cmake/OmplSemanticDependencies.cmake
    DESTINATION ${OMPL_SEMANTIC_CMAKE_DIR})
install(DIRECTORY ontology_rules/knowledge/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_semantic/knowledge OPTIONAL)
