# Installs the build tree into a scratch prefix and builds a downstream project against it.
add_test(NAME consumer_find_package
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
        -DSCENE=${PROJECT_SOURCE_DIR}/scenes/pen_penbox/scene.yaml
        -DEXPECTED_BODIES=2
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600 LABELS "consumer;install")
