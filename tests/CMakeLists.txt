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

# Layers: a file of a layer compiles against the headers of its own and lower layers, and
# fails to compile when it includes a header of a layer above (tests/layers/README.md).
get_target_property(HYDEM_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
function(add_layer_probe layer header should_compile)
  string(REGEX REPLACE "/.*" "" folder ${header})
  if(should_compile)
    set(name layers.${layer}_sees_${folder})
  else()
    set(name layers.${layer}_cannot_see_${folder})
  endif()
  set(LAYER ${layer})
  set(HEADER ${header})
  set(probe ${CMAKE_BINARY_DIR}/layer_probes/${name}.cpp)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/layers/include_probe.cpp.in ${probe} @ONLY)
  set(includes)
  foreach(d ${HYDEM_EIGEN_INCLUDES})
    list(APPEND includes -isystem ${d})
  endforeach()
  add_test(NAME ${name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${HYDEM_LAYER_ROOTS}/${layer} ${includes} ${probe})
  if(NOT should_compile)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()
add_layer_probe(core core/world.hpp TRUE)
add_layer_probe(core loops/slot_loops.hpp FALSE)
add_layer_probe(core effects/contact_forces.hpp FALSE)
add_layer_probe(loops loops/slot_loops.hpp TRUE)
add_layer_probe(loops laws/hertz_mindlin.hpp FALSE)
add_layer_probe(laws laws/coulomb_friction.hpp TRUE)
add_layer_probe(laws effects/contact_forces.hpp FALSE)
add_layer_probe(observables observables/stress.hpp TRUE)
add_layer_probe(observables effects/servo_control.hpp FALSE)
add_layer_probe(effects effects/contact_forces.hpp TRUE)
add_layer_probe(effects stepping/stiffness_time_step.hpp FALSE)
add_layer_probe(effects scene/effect_registry.hpp FALSE)
add_layer_probe(stepping stepping/stiffness_time_step.hpp TRUE)
add_layer_probe(stepping scene/effect_registry.hpp FALSE)
add_layer_probe(io io/xyzr_text.hpp TRUE)
add_layer_probe(io observables/stress.hpp FALSE)
add_layer_probe(scene scene/effect_registry.hpp TRUE)
add_layer_probe(scene protocols/triaxial.hpp FALSE)
add_layer_probe(protocols protocols/triaxial.hpp TRUE)
add_layer_probe(protocols app/commands.hpp FALSE)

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
