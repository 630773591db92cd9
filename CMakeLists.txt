cmake_minimum_required(VERSION 3.20)
project(hydem VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Sanitizers: ON (= address,undefined), address, undefined, or OFF. Undefined behaviour is
# fatal (-fno-sanitize-recover): a UBSan report fails the test that triggered it.
set(HYDEM_SANITIZE OFF CACHE STRING "Sanitizers to build with: OFF, ON (address,undefined), address, undefined")
option(HYDEM_BUILD_TESTS "Build the GoogleTest suite" ON)

# Bit-reproducibility: no fast-math, no fused multiply-add contraction, so the same
# source gives the same rounding on every machine of this architecture.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(HYDEM_SANITIZE)
  if(HYDEM_SANITIZE STREQUAL "ON")
    set(HYDEM_SANITIZERS "address,undefined")
  elseif(HYDEM_SANITIZE MATCHES "^(address|undefined|address,undefined|undefined,address)$")
    set(HYDEM_SANITIZERS "${HYDEM_SANITIZE}")
  else()
    message(FATAL_ERROR "HYDEM_SANITIZE=${HYDEM_SANITIZE}: allowed OFF, ON, address, undefined, address,undefined")
  endif()
  add_compile_options(-fsanitize=${HYDEM_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HYDEM_SANITIZERS} -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

add_subdirectory(solver)
add_subdirectory(bench)

if(HYDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
