# Bad-input corpus for scene files: every NAME.yaml here must make `ompl-semantic check` exit 2 with stderr
# matching the regex in NAME.err (a NAME.bug file marks a known bug: the case is skipped with its text).
# Also checks `check` and `check --json` on the shipped scenes.
if(NOT TARGET ompl-semantic)
    return()
endif()
find_package(nlohmann_json REQUIRED)
ompl_semantic_add_test(test_corpus test_corpus.cpp nlohmann_json::nlohmann_json)
add_dependencies(test_corpus ompl-semantic)
target_compile_definitions(test_corpus PRIVATE
    OMPL_SEMANTIC_CLI="$<TARGET_FILE:ompl-semantic>"
    OMPL_SEMANTIC_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
