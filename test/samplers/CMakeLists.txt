# Samplers tests: OMPL and Eigen only (the peg-in-hole checker of the drop-in test is analytic).
foreach(_t orientation_spec funnel region conformance key_configuration drop_in)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.cpp)
        ompl_semantic_add_test(samplers_test_${_t} test_${_t}.cpp ompl_semantic::samplers)
    endif()
endforeach()
