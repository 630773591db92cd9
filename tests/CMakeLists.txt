find_package(GTest REQUIRED)
include(GoogleTest)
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
