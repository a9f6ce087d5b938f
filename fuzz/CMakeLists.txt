# libFuzzer targets: a project of its own, configured with clang (not part of the main build):
#   fuzz/run-fuzzers.sh [SECONDS] [BUILD_DIR]     (build-fuzz/ by default), or by hand:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz -j2
# The navdata / AT-parser target is built by fuzz/navdata/run.sh.
cmake_minimum_required(VERSION 3.22)
project(ArDroneLabFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
get_filename_component(ARDRONE_FUZZ_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

set(ARDRONE_FUZZ_SANITIZERS "fuzzer-no-link,address,undefined")
# The core sources the loaders need, instrumented (matio itself is the system library).
file(GLOB ARDRONE_FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${ARDRONE_FUZZ_ROOT}/core/flightdata/*.cpp
     ${ARDRONE_FUZZ_ROOT}/core/io/*.cpp)
add_library(ardrone_fuzz_io STATIC ${ARDRONE_FUZZ_IO_SOURCES}
            ${ARDRONE_FUZZ_ROOT}/core/common/decimal.cpp
            ${ARDRONE_FUZZ_ROOT}/core/common/format.cpp
            ${ARDRONE_FUZZ_ROOT}/core/common/input_file.cpp)
target_include_directories(ardrone_fuzz_io PUBLIC ${ARDRONE_FUZZ_ROOT})
# zlib: the integrity check of compressed MAT variables (core/flightdata/mat_integrity.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(ardrone_fuzz_io PUBLIC Eigen3::Eigen PkgConfig::MATIO ZLIB::ZLIB)
target_compile_options(ardrone_fuzz_io PUBLIC -g -O1 -fno-omit-frame-pointer
                       -fsanitize=${ARDRONE_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined)
target_link_options(ardrone_fuzz_io PUBLIC -fsanitize=address,undefined)

add_executable(flight_file_fuzzer flight_file_fuzzer.cpp)
target_link_libraries(flight_file_fuzzer PRIVATE ardrone_fuzz_io)
target_link_options(flight_file_fuzzer PRIVATE -fsanitize=fuzzer)

# Writes the seed corpus (small files made by the project's own writers, never real flights).
add_executable(flight_corpus_generator make_flight_corpus.cpp)
target_link_libraries(flight_corpus_generator PRIVATE ardrone_fuzz_io)

# The loaders read MAT files through the helper program (core/flightdata/mat_file.h), looked up
# beside the running fuzzer; it is instrumented too but runs as a process of its own.
add_executable(ardrone-mat-copy ${ARDRONE_FUZZ_ROOT}/core/tools/mat_copy_main.cpp)
target_link_libraries(ardrone-mat-copy PRIVATE ardrone_fuzz_io)
add_dependencies(flight_file_fuzzer ardrone-mat-copy)
add_dependencies(flight_corpus_generator ardrone-mat-copy)
