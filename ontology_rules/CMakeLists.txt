# The Datalog engine: yaml-cpp only, no OMPL, FCL or assimp.
file(GLOB OMPL_SEMANTIC_DATALOG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ompl_semantic_datalog ${OMPL_SEMANTIC_DATALOG_SOURCES})
add_library(ompl_semantic::datalog ALIAS ompl_semantic_datalog)
set_target_properties(ompl_semantic_datalog PROPERTIES EXPORT_NAME datalog OUTPUT_NAME ompl_semantic_datalog)
target_include_directories(ompl_semantic_datalog PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_semantic_datalog PUBLIC yaml-cpp::yaml-cpp)
target_compile_definitions(ompl_semantic_datalog PUBLIC
    $<BUILD_INTERFACE:OMPL_SEMANTIC_KNOWLEDGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/knowledge">
    $<INSTALL_INTERFACE:OMPL_SEMANTIC_KNOWLEDGE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_semantic/knowledge">)
# The compiled library looks there when the source tree it was built from is gone (an installed package).
target_compile_definitions(ompl_semantic_datalog PRIVATE
    OMPL_SEMANTIC_INSTALLED_KNOWLEDGE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_semantic/knowledge")
install(TARGETS ompl_semantic_datalog EXPORT ompl_semanticTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
