# cmake -P script: install BUILD_DIR into WORK_DIR/prefix, configure and build PROJECT_DIR against it,
# run the consumer on SCENE and check that it reports EXPECTED_BODIES bodies; then build the README's examples
# (EXAMPLES_DIR) against the same prefix and run each on the paper's scenes (experiments under SOURCE_DIR).
foreach(var BUILD_DIR PROJECT_DIR EXAMPLES_DIR SOURCE_DIR WORK_DIR SCENE EXPECTED_BODIES GENERATOR)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "run_consumer.cmake: ${var} is not set")
    endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
    endif()
    set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/ompl_semantic/environment/Scene.h)
    message(FATAL_ERROR "the install has no ompl_semantic/environment/Scene.h")
endif()
file(GLOB_RECURSE config ${prefix}/*/ompl_semanticConfig.cmake)
if(NOT config)
    message(FATAL_ERROR "the install has no ompl_semanticConfig.cmake")
endif()

set(compiler_arg)
if(CXX_COMPILER)
    set(compiler_arg -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run("configure consumer" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${build} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=RelWithDebInfo ${compiler_arg})
run("build consumer" ${CMAKE_COMMAND} --build ${build})

find_program(consumer_exe consumer PATHS ${build} NO_DEFAULT_PATH)
if(NOT consumer_exe)
    message(FATAL_ERROR "consumer executable not found in ${build}")
endif()
run("run consumer" ${consumer_exe} ${SCENE})
if(NOT run_output MATCHES "bodies: ${EXPECTED_BODIES}\n")
    message(FATAL_ERROR "unexpected consumer output:\n${run_output}")
endif()
message(STATUS "consumer output:\n${run_output}")

# The examples, built as a user builds them.
set(examples ${WORK_DIR}/examples)
run("configure examples" ${CMAKE_COMMAND} -S ${EXAMPLES_DIR} -B ${examples} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=RelWithDebInfo ${compiler_arg})
run("build examples" ${CMAKE_COMMAND} --build ${examples})
set(pen ${SOURCE_DIR}/config/pen_penbox_plan.yaml)
set(sorter ${SOURCE_DIR}/config/shape_sorter_plan.yaml)

# expect(OUTPUT_REGEX command...): exit status 0 and stdout matching OUTPUT_REGEX.
function(expect regex)
    run("${ARGN}" ${ARGN})
    if(NOT run_output MATCHES "${regex}")
        message(FATAL_ERROR "${ARGN}: output does not match '${regex}':\n${run_output}")
    endif()
    message(STATUS "${ARGN}:\n${run_output}")
endfunction()

expect("solved by GTO in [0-9.e-]+ s; goal place P2\n" ${examples}/plan_action ${pen} 0 30)
expect("solved by GTO in [0-9.e-]+ s; goal place P[0-9]+\n" ${examples}/plan_action ${sorter} 2 30)
expect("RRTConnect with the funnel solved" ${examples}/drop_in_funnel ${sorter} 2 30)
# OMPL's default Request simplifies every solution: this crashed on a QuerySetup before it made its simplifier.
expect("geometric_GTO: solved 2 of 2\n" ${examples}/benchmark_strategies ${sorter} 2 5 2 ${WORK_DIR}/sorter.log)
expect("geometric_GTO: solved 1 of 1\n" ${examples}/benchmark_strategies ${pen} 0 10 1 ${WORK_DIR}/pen.log)
find_program(statistics ompl_benchmark_statistics REQUIRED)
run("ompl_benchmark_statistics" ${statistics} ${WORK_DIR}/sorter.log ${WORK_DIR}/pen.log -d ${WORK_DIR}/results.db)
find_program(sqlite sqlite3 REQUIRED)
run("read the database" ${sqlite} ${WORK_DIR}/results.db
    "SELECT plannerConfigs.name, count(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name")
if(NOT run_output STREQUAL "geometric_GO|3\ngeometric_GTO|3\ngeometric_RRTConnect|3\n")
    message(FATAL_ERROR "unexpected runs in the benchmark database:\n${run_output}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
