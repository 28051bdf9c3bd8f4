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

# Sanitizers and fuzzing (docs/hardening.md). Both instrument every target of the project; the libraries
# it links (OMPL, FCL, assimp, yaml-cpp, Boost) are the system's, uninstrumented. A UBSan report aborts
# (no recovery), so that it fails the test.
set(_ompl_semantic_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
if(OMPL_SEMANTIC_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "OMPL_SEMANTIC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Coverage instrumentation everywhere; the fuzz targets alone link libFuzzer (-fsanitize=fuzzer).
    add_compile_options(-fsanitize=fuzzer-no-link ${_ompl_semantic_sanitize_flags})
    add_link_options(-fsanitize=address,undefined)
elseif(OMPL_SEMANTIC_SANITIZE)
    add_compile_options(${_ompl_semantic_sanitize_flags})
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
