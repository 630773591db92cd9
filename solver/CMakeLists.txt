# One static library per layer, bottom up. A layer links only the layers below it and
# compiles against an include root that holds only its own folder and theirs (links in
# the build tree), so a file that includes a layer above its own fails to compile
# (tests/layers/ checks that it does). `solver` is all of them, for the tests.
set(HYDEM_LAYER_ROOTS ${CMAKE_BINARY_DIR}/layer_roots CACHE INTERNAL "the layers' include roots")
function(hydem_layer name)
  cmake_parse_arguments(L "" "" "BELOW;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(dirs ${name})
  foreach(b ${L_BELOW})
    list(APPEND dirs ${HYDEM_LAYER_DIRS_${b}})
  endforeach()
  list(REMOVE_DUPLICATES dirs)
  set(HYDEM_LAYER_DIRS_${name} ${dirs} PARENT_SCOPE)
  set(root ${HYDEM_LAYER_ROOTS}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(d ${dirs})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${d} ${root}/${d} SYMBOLIC)
  endforeach()
  set(target hydem_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PRIVATE ${root})
    target_link_libraries(${target} PUBLIC ${L_LIBS})
    foreach(b ${L_BELOW})
      target_link_libraries(${target} PUBLIC hydem_${b})
    endforeach()
  else()  # headers only
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${L_LIBS})
    foreach(b ${L_BELOW})
      target_link_libraries(${target} INTERFACE hydem_${b})
    endforeach()
  endif()
endfunction()

hydem_layer(core LIBS Eigen3::Eigen TBB::tbb)
hydem_layer(loops BELOW core)
hydem_layer(laws BELOW core)
hydem_layer(observables BELOW core)
hydem_layer(effects BELOW core loops laws observables)
hydem_layer(stepping BELOW effects)
hydem_layer(io BELOW core LIBS HDF5::HDF5)
hydem_layer(console BELOW core)
hydem_layer(scene BELOW effects stepping LIBS yaml-cpp::yaml-cpp)
hydem_layer(protocols BELOW scene io console)
target_compile_definitions(hydem_core PUBLIC HYDEM_VERSION="${PROJECT_VERSION}")

add_library(solver INTERFACE)
target_include_directories(solver INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solver INTERFACE hydem_protocols)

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
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/laws/contact_batch.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
