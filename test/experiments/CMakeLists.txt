find_package(nlohmann_json REQUIRED)
ompl_semantic_add_test(experiments_test_bench test_bench.cpp ompl_semantic::ompl_semantic nlohmann_json::nlohmann_json)
target_compile_definitions(experiments_test_bench PRIVATE OMPL_SEMANTIC_CLI="$<TARGET_FILE:ompl-semantic>")
add_dependencies(experiments_test_bench ompl-semantic)
