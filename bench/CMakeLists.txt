# Google Benchmark programs (Debian libbenchmark-dev). Build with -DARDRONE_BUILD_BENCH=ON.
find_package(benchmark QUIET)
ardrone_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
file(GLOB ARDRONE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${ARDRONE_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^bench_gui_")
    # GUI benchmarks drive the panels offscreen (QT_QPA_PLATFORM set in their main()).
    target_link_libraries(${name} PRIVATE ardrone_app ardrone_widgets benchmark::benchmark)
  else()
    target_link_libraries(${name} PRIVATE ardrone_core benchmark::benchmark)
  endif()
  target_compile_definitions(${name} PRIVATE ARDRONE_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
    ARDRONE_FLIGHT_DATA_DIR="${ARDRONE_SHARED_DIR}/flight-data")
  ardrone_set_warnings(${name})
endforeach()

# Not a benchmark: the figure of issue 24's emulator measure (real vs emulated Table 1 flights).
add_executable(emulated_flights_figure emulated_flights_figure.cpp)
target_link_libraries(emulated_flights_figure PRIVATE ardrone_widgets)
ardrone_set_warnings(emulated_flights_figure)
