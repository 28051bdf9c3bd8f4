# 2D polygon geometry (ear clipping, convex partition, ring helpers): below the environment model, the
# validators and the features, and a target of its own so that it can use nothing but Eigen.
file(GLOB OMPL_SEMANTIC_POLYGON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/polygon/*.cpp)
add_library(ompl_semantic_polygon ${OMPL_SEMANTIC_POLYGON_SOURCES})
add_library(ompl_semantic::polygon ALIAS ompl_semantic_polygon)
set_target_properties(ompl_semantic_polygon PROPERTIES EXPORT_NAME polygon OUTPUT_NAME ompl_semantic_polygon)
target_include_directories(ompl_semantic_polygon PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_semantic_polygon PUBLIC Eigen3::Eigen)
install(TARGETS ompl_semantic_polygon EXPORT ompl_semanticTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The environment model, query constructor, strategy planners, experiments and the CLI.
file(GLOB_RECURSE OMPL_SEMANTIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER OMPL_SEMANTIC_SOURCES EXCLUDE REGEX ".*/src/(cli|polygon)/.*")
find_package(nlohmann_json REQUIRED)
add_library(ompl_semantic_core ${OMPL_SEMANTIC_SOURCES})
add_library(ompl_semantic::ompl_semantic ALIAS ompl_semantic_core)
set_target_properties(ompl_semantic_core PROPERTIES EXPORT_NAME ompl_semantic OUTPUT_NAME ompl_semantic)
target_include_directories(ompl_semantic_core PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_semantic_core
    PUBLIC ompl_semantic::polygon ompl_semantic::datalog ompl_semantic::samplers ompl::ompl fcl Eigen3::Eigen yaml-cpp::yaml-cpp
    PRIVATE assimp::assimp Boost::graph $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

file(GLOB OMPL_SEMANTIC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
if(OMPL_SEMANTIC_CLI_SOURCES)
    find_package(CLI11 REQUIRED)
    find_package(nlohmann_json REQUIRED)
    add_executable(ompl-semantic ${OMPL_SEMANTIC_CLI_SOURCES})
    target_link_libraries(ompl-semantic PRIVATE ompl_semantic::ompl_semantic assimp::assimp CLI11::CLI11
        nlohmann_json::nlohmann_json)
    install(TARGETS ompl-semantic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(TARGETS ompl_semantic_core EXPORT ompl_semanticTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
