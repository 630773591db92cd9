file(GLOB_RECURSE HYDEM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/observables/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)

add_library(solver STATIC ${HYDEM_LIB_SOURCES})
target_include_directories(solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(solver PUBLIC HYDEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(solver PUBLIC Eigen3::Eigen TBB::tbb HDF5::HDF5 yaml-cpp::yaml-cpp)

file(GLOB HYDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(hydem ${HYDEM_APP_SOURCES})
target_link_libraries(hydem PRIVATE solver CLI11::CLI11)
set_target_properties(hydem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
