# Motion validators: the swept-volume validator, its convex pieces, and its agreement with the discrete one.
ompl_semantic_add_test(test_validators_pieces test_pieces.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_validators_swept test_swept.cpp ompl_semantic::ompl_semantic)
ompl_semantic_add_test(test_validators_agreement test_agreement.cpp ompl_semantic::ompl_semantic)

if(OMPL_SEMANTIC_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
        add_executable(bench_validators bench_validators.cpp)
        target_link_libraries(bench_validators PRIVATE ompl_semantic::ompl_semantic benchmark::benchmark)
        target_compile_definitions(bench_validators PRIVATE OMPL_SEMANTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                            OMPL_SEMANTIC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
    else()
        message(STATUS "Google Benchmark not found: bench_validators is not built")
    endif()
endif()
