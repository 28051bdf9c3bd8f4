# Fuzz targets (docs/hardening.md). Every build has one replay driver per target (ReplayMain.cpp instead of
# libFuzzer) and a CTest that runs it on the target's regression inputs (regressions/<target>/, crashes
# found by fuzzing and fixed) and on its seed corpus, so that no finding can come back unnoticed; in the
# sanitizer build this runs under ASan/UBSan. With OMPL_SEMANTIC_FUZZ=ON (clang) the libFuzzer binaries
# fuzz_<target> are built too; scripts/fuzz.sh runs them.
if(NOT TARGET ompl_semantic::ompl_semantic)
    return()
endif()

set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_src ${PROJECT_SOURCE_DIR})

# The seed corpus of fuzz_rules: the rules of the shipped knowledge and of the engine's golden cases,
# extracted at build time (nothing is copied into git).
set(_rules_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/rules)
file(GLOB_RECURSE _rule_sources CONFIGURE_DEPENDS ${_src}/ontology_rules/knowledge/*.yaml ${_src}/test/datalog/cases/*.yaml)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/seeds/rules.stamp
    COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${_rules_seeds}
        "-DSOURCES=${_src}/ontology_rules/knowledge,${_src}/test/datalog/cases"
        -P ${_fuzz_dir}/extract_rules.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/seeds/rules.stamp
    DEPENDS ${_rule_sources} ${_fuzz_dir}/extract_rules.cmake
    COMMENT "Extracting the fuzz_rules seed corpus")
add_custom_target(fuzz_rules_seeds DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/seeds/rules.stamp)

# Seed directories per target (read-only for libFuzzer; it recurses into them): the shipped files and the
# bad-input corpus of test/corpus/ (its .err files are harmless noise).
set(OMPL_SEMANTIC_FUZZ_SEEDS_scene ${_src}/scenes)
set(OMPL_SEMANTIC_FUZZ_SEEDS_knowledge ${_src}/config ${_src}/ontology_rules/knowledge ${_src}/test/datalog/cases)
set(OMPL_SEMANTIC_FUZZ_SEEDS_rules ${_rules_seeds})
foreach(_pair scene:scene knowledge:knowledge knowledge:campaign knowledge:experiment)
    string(REPLACE ":" ";" _pair ${_pair})
    list(GET _pair 0 _t)
    list(GET _pair 1 _d)
    if(IS_DIRECTORY ${_src}/test/corpus/${_d})
        list(APPEND OMPL_SEMANTIC_FUZZ_SEEDS_${_t} ${_src}/test/corpus/${_d})
    endif()
endforeach()
set(OMPL_SEMANTIC_FUZZ_LIBS_scene ompl_semantic::ompl_semantic)
set(OMPL_SEMANTIC_FUZZ_LIBS_knowledge ompl_semantic::ompl_semantic)
set(OMPL_SEMANTIC_FUZZ_LIBS_rules ompl_semantic::datalog)

set(_manifest "")
foreach(_t scene knowledge rules)
    # Plain replay driver and its regression test (every build).
    add_executable(fuzz_${_t}_replay fuzz_${_t}.cpp ReplayMain.cpp)
    target_link_libraries(fuzz_${_t}_replay PRIVATE ${OMPL_SEMANTIC_FUZZ_LIBS_${_t}})
    add_dependencies(fuzz_${_t}_replay fuzz_rules_seeds)
    add_test(NAME fuzz_regressions_${_t}
        COMMAND fuzz_${_t}_replay ${_fuzz_dir}/regressions/${_t} ${OMPL_SEMANTIC_FUZZ_SEEDS_${_t}})
    set_tests_properties(fuzz_regressions_${_t} PROPERTIES TIMEOUT 600 LABELS "fuzz;regression")

    # libFuzzer binary (fuzz build only).
    if(OMPL_SEMANTIC_FUZZ)
        add_executable(fuzz_${_t} fuzz_${_t}.cpp)
        target_link_libraries(fuzz_${_t} PRIVATE ${OMPL_SEMANTIC_FUZZ_LIBS_${_t}})
        target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
        add_dependencies(fuzz_${_t} fuzz_rules_seeds)
        list(JOIN OMPL_SEMANTIC_FUZZ_SEEDS_${_t} " " _seeds)
        string(APPEND _manifest "${_t}|$<TARGET_FILE:fuzz_${_t}>|${_fuzz_dir}/${_t}.dict|${_fuzz_dir}/regressions/${_t}|${_seeds}\n")
    endif()
endforeach()

if(OMPL_SEMANTIC_FUZZ)
    # One line per target for scripts/fuzz.sh: name|binary|dictionary|regressions|seed dirs.
    file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzz_targets.txt CONTENT "${_manifest}")
    add_custom_target(fuzz_targets DEPENDS fuzz_scene fuzz_knowledge fuzz_rules)
endif()
