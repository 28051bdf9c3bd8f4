# Installs the build tree into a scratch prefix, builds a downstream project and the README's examples against
# it, and runs them on the paper's scenes.
add_test(NAME consumer_find_package
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
        -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/ompl_semantic/examples
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
        -DSCENE=${PROJECT_SOURCE_DIR}/scenes/pen_penbox/scene.yaml
        -DEXPECTED_BODIES=2
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600 LABELS "consumer;install")

# The README's C++ blocks are the examples' files, character for character.
add_test(NAME readme_shows_the_examples
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.cmake)

# The README's output blocks are what the CLI prints (readme_outputs.cmake): examples are run, not typed.
if(TARGET ompl-semantic)
    add_test(NAME readme_shows_the_cli_output
        COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLI=$<TARGET_FILE:ompl-semantic>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_outputs.cmake)
    set_tests_properties(readme_shows_the_cli_output PROPERTIES TIMEOUT 600)
endif()
