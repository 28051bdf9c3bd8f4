ompl_semantic_add_test(parts_test_part_pegs test_part_pegs.cpp ompl_semantic::ompl_semantic)
target_compile_definitions(parts_test_part_pegs PRIVATE OMPL_SEMANTIC_CLI="$<TARGET_FILE:ompl-semantic>")
add_dependencies(parts_test_part_pegs ompl-semantic)
