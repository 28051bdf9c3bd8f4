# Finds the dependencies of ompl_semantic and wraps OMPL (which exports only variables) in one
# imported target, ompl::ompl. Shared by the build tree and by the installed package config.
include(CMakeFindDependencyMacro)

find_dependency(yaml-cpp)
if(NOT TARGET yaml-cpp::yaml-cpp)
    # Debian 12's yaml-cpp 0.7 exports the target without a namespace.
    add_library(yaml-cpp::yaml-cpp INTERFACE IMPORTED)
    set_target_properties(yaml-cpp::yaml-cpp PROPERTIES INTERFACE_LINK_LIBRARIES yaml-cpp)
endif()
find_dependency(Eigen3)
find_dependency(Boost COMPONENTS graph filesystem serialization system)
find_dependency(fcl)
find_dependency(assimp)

find_dependency(ompl)
if(NOT TARGET ompl::ompl)
    add_library(ompl::ompl INTERFACE IMPORTED)
    set_target_properties(ompl::ompl PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES};Boost::serialization;Boost::filesystem;Boost::system")
endif()
