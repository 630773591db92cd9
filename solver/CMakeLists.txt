file(GLOB_RECURSE HYDEM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loops/*.cpp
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
# The commit `hydem --version` names; configure runs again when HEAD moves.
set(HYDEM_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --abbrev=12
                  OUTPUT_VARIABLE HYDEM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  foreach(f logs/HEAD HEAD)
    if(EXISTS ${PROJECT_SOURCE_DIR}/.git/${f})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/${f})
    endif()
  endforeach()
endif()
# Only the file that reports them sees the paths and the commit: a new commit recompiles it alone.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/app/data_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "HYDEM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";HYDEM_COMMIT=\"${HYDEM_COMMIT}\"")
install(TARGETS hydem RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/scenes/ DESTINATION share/hydem/scenes FILES_MATCHING PATTERN "*.yaml")
install(FILES ${PROJECT_SOURCE_DIR}/data/sand1300_loose.txt ${PROJECT_SOURCE_DIR}/data/README.md
        DESTINATION share/hydem/data)
set_target_properties(hydem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The contact batch's loop is vectorised across pairs: these let the compiler evaluate both
# sides of a select and use vector sqrt. Neither changes a result (no trap handlers, errno
# unread).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/effects/contact_batch.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
