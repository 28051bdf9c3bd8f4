# Tests of the Datalog engine and the shipped knowledge (ompl_semantic::datalog only).
ompl_semantic_add_test(test_datalog_golden test_golden.cpp ompl_semantic::datalog)
ompl_semantic_add_test(test_datalog_api test_api.cpp ompl_semantic::datalog)
ompl_semantic_add_test(test_datalog_knowledge test_knowledge.cpp ompl_semantic::datalog)

if(OMPL_SEMANTIC_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
        add_executable(bench_datalog bench_datalog.cpp)
        target_link_libraries(bench_datalog PRIVATE ompl_semantic::datalog benchmark::benchmark)
    else()
        message(STATUS "Google Benchmark not found: bench_datalog is not built")
    endif()
endif()
