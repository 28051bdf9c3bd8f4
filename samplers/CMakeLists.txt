# OMPL samplers: OMPL and Eigen only, never the scene.
file(GLOB OMPL_SEMANTIC_SAMPLERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ompl_semantic_samplers ${OMPL_SEMANTIC_SAMPLERS_SOURCES})
add_library(ompl_semantic::samplers ALIAS ompl_semantic_samplers)
set_target_properties(ompl_semantic_samplers PROPERTIES EXPORT_NAME samplers OUTPUT_NAME ompl_semantic_samplers)
target_include_directories(ompl_semantic_samplers PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_semantic_samplers PUBLIC ompl::ompl Eigen3::Eigen)
install(TARGETS ompl_semantic_samplers EXPORT ompl_semanticTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
