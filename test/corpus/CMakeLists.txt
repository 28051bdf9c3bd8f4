# Bad-input corpus: one folder per kind of input (scene/, mesh/, knowledge/, campaign/); every NAME.yaml must make
# the CLI exit 2 with stderr matching the regexes in NAME.err (see test_corpus.cpp). Also runs the Datalog
# golden error cases through `ompl-semantic query`, and checks `check` and `check --json` on the shipped scenes.
if(NOT TARGET ompl-semantic)
    return()
endif()
find_package(nlohmann_json REQUIRED)
ompl_semantic_add_test(test_corpus test_corpus.cpp nlohmann_json::nlohmann_json)
add_dependencies(test_corpus ompl-semantic)
target_compile_definitions(test_corpus PRIVATE
    OMPL_SEMANTIC_CLI="$<TARGET_FILE:ompl-semantic>"
    OMPL_SEMANTIC_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    OMPL_SEMANTIC_CORPUS_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
    OMPL_SEMANTIC_DATALOG_CASES="${PROJECT_SOURCE_DIR}/test/datalog/cases")
