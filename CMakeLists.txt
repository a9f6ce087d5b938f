cmake_minimum_required(VERSION 3.22)
project(ArDroneLabWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Modeling, control analysis and identification workbench for the Parrot AR.Drone lab")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The standard CTest switch (README's first command builds only the target ardrone-lab).
option(BUILD_TESTING "Build the Qt Test suites and the structure and packaging checks" ON)
option(ARDRONE_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
# The fuzz targets are their own clang project: fuzz/run-fuzzers.sh (see fuzz/CMakeLists.txt).

include(cmake/Compiler.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Layering.cmake)
include(cmake/Precompiled.cmake)

# Where the real flights live (never copied into the repository); tests skip without them.
set(ARDRONE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The course's shared folder (lab, flight-data)")

if(BUILD_TESTING)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(ARDRONE_BUILD_BENCH)
  # The benchmarks include "bench/..." from the root (no layering for them).
  include_directories(${CMAKE_SOURCE_DIR})
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
