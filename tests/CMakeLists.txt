find_package(GTest REQUIRED)
include(GoogleTest)

# Fast physics and infrastructure tests.
file(GLOB_RECURSE HYDEM_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/determinism/*.cpp)
add_executable(hydem_tests ${HYDEM_TEST_SOURCES})
target_include_directories(hydem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydem_tests PRIVATE solver GTest::gtest_main)
add_dependencies(hydem_tests hydem)
target_compile_definitions(hydem_tests PRIVATE
  HYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDEM_BINARY="$<TARGET_FILE:hydem>")
gtest_discover_tests(hydem_tests DISCOVERY_TIMEOUT 60)

# Protocol tests: they share one small packed sample, made once by a CTest fixture.
set(HYDEM_TEST_DATA ${CMAKE_BINARY_DIR}/test_data)
file(GLOB HYDEM_PROTOCOL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
add_executable(hydem_protocol_tests ${HYDEM_PROTOCOL_TEST_SOURCES})
target_include_directories(hydem_protocol_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydem_protocol_tests PRIVATE solver GTest::gtest_main)
add_dependencies(hydem_protocol_tests hydem)
target_compile_definitions(hydem_protocol_tests PRIVATE
  HYDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDEM_TEST_DATA="${HYDEM_TEST_DATA}"
  HYDEM_BINARY="$<TARGET_FILE:hydem>")
add_test(NAME fixture.pack_sample200
  COMMAND ${CMAKE_COMMAND} -E env sh -c
    "mkdir -p ${HYDEM_TEST_DATA} && $<TARGET_FILE:hydem> pack --count 200 --porosity 0.42 --seed 3 --quiet --overwrite --scene ${PROJECT_SOURCE_DIR}/config/scenes/packing.yaml --out ${HYDEM_TEST_DATA}/sample200.h5")
set_tests_properties(fixture.pack_sample200 PROPERTIES FIXTURES_SETUP sample200)
gtest_discover_tests(hydem_protocol_tests DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED sample200)

# Workflow tests (pytest under Debian's interpreter): the DAG plan, the analyses, the
# accuracy-cost study, the job-time reader, the smoke run end to end, and the README's
# cluster command through Snakemake's SLURM executor (stand-in scheduler commands).
function(add_workflow_pytest name file timeout)
  add_test(NAME workflow.${name}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/workflow/${file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(workflow.${name} PROPERTIES TIMEOUT ${timeout} ${ARGN})
endfunction()
add_workflow_pytest(plan test_workflow_plan.py 600)
add_workflow_pytest(paper_analyses test_paper_analyses.py 300)
add_workflow_pytest(ensemble_stats test_ensemble_stats.py 120)
add_workflow_pytest(stress_dilatancy test_stress_dilatancy.py 120)
add_workflow_pytest(accuracy_cost test_accuracy_cost.py 600)
add_workflow_pytest(rolling_study test_rolling_study.py 300)
add_workflow_pytest(quasi_static test_quasi_static.py 600)
add_workflow_pytest(smoke_end_to_end test_smoke_workflow.py 1500 RUN_SERIAL TRUE)
add_workflow_pytest(slurm_profile test_slurm_profile.py 600)

# Table-driven bad-input sweep (issue 8): pytest over the hydem binary.
add_test(NAME stability.bad_input
  COMMAND ${CMAKE_COMMAND} -E env HYDEM=$<TARGET_FILE:hydem> HYDEM_SAMPLE=${HYDEM_TEST_DATA}/sample200.h5
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_bad_input.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(stability.bad_input PROPERTIES FIXTURES_REQUIRED sample200 TIMEOUT 600)
add_test(NAME stability.hard_cases
  COMMAND ${CMAKE_COMMAND} -E env HYDEM=$<TARGET_FILE:hydem> HYDEM_SAMPLE=${HYDEM_TEST_DATA}/sample200.h5
          /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_hard_cases.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(stability.hard_cases PROPERTIES FIXTURES_REQUIRED sample200 TIMEOUT 900)
add_test(NAME stability.energy_ledger
  COMMAND ${CMAKE_COMMAND} -E env HYDEM=$<TARGET_FILE:hydem> HYDEM_SAMPLE=${HYDEM_TEST_DATA}/sample200.h5
          /usr/bin/python3 -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_energy_ledger.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(stability.energy_ledger PROPERTIES FIXTURES_REQUIRED sample200 TIMEOUT 900)
# `hydem bench` end to end on short runs, and the LIGGGHTS deck it feeds (no LIGGGHTS needed).
add_test(NAME stability.bench_command
  COMMAND ${CMAKE_COMMAND} -E env HYDEM=$<TARGET_FILE:hydem>
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/stability/test_bench_command.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(stability.bench_command PROPERTIES TIMEOUT 300)
# The product as a stranger gets it: an install to a fresh prefix, a clone elsewhere.
add_test(NAME product.standalone
  COMMAND ${CMAKE_COMMAND} -E env HYDEM_BUILD_DIR=${CMAKE_BINARY_DIR} HYDEM_SAMPLE=${HYDEM_TEST_DATA}/sample200.h5
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/product/test_standalone.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(product.standalone PROPERTIES FIXTURES_REQUIRED sample200 TIMEOUT 600)
