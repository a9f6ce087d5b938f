# One Qt Test executable per area, the folders mirroring the sources: tests/core/<area>,
# tests/widgets (panels/), tests/app; each folder's CMakeLists.txt calls ardrone_add_qtest().
# tests/screenshots is a screenshot tool (no test); tests/structure checks the include layering.
set(CMAKE_AUTOMOC ON)

# Each test reuses its library family's precompiled header (ardrone_core: Eigen; ardrone_widgets:
# Eigen, qcustomplot.h, QtWidgets). QtTest stays out of it: it tests QT_TESTCASE_SOURCEDIR,
# which differs per folder, so GCC would refuse the header ("not used because ...").
# The core tests alone (.ci/run builds them with the sanitizers).
add_custom_target(ardrone-core-tests)

# ardrone_add_qtest(name SOURCES ... [LIBS ...] [LABELS ...] [LONG_FUNCTIONS]): labels "core"
# (tests/core/) or "gui" (tests/widgets/, tests/app/, which link ardrone_app), "real-data" when a
# source reads the course's flights, plus LABELS (e.g. slow). Each test runs in its own TMPDIR.
# LONG_FUNCTIONS: a test function may take longer than Qt Test's 300 s per function (under the
# sanitizers' -O0 build on a loaded machine), 900 s allowed; CTest starts such a test first.
function(ardrone_add_qtest name)
  cmake_parse_arguments(ARG "LONG_FUNCTIONS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  file(RELATIVE_PATH area ${ARDRONE_TESTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  if(area MATCHES "^core(/|$)")
    set(family core)
  else()
    set(family gui)
  endif()
  set(labels ${family} ${ARG_LABELS})
  foreach(source ${ARG_SOURCES})
    file(READ ${source} text)
    if(text MATCHES "ARDRONE_REQUIRE_REAL_FLIGHTS|ARDRONE_FLIGHT_DATA_DIR|realFlight")
      list(APPEND labels real-data)
    endif()
  endforeach()
  list(REMOVE_DUPLICATES labels)

  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${ARDRONE_TESTS_DIR})
  target_link_libraries(${name} PRIVATE ardrone_core Qt6::Test ${ARG_LIBS})
  if(family STREQUAL "gui")
    target_link_libraries(${name} PRIVATE ardrone_app)
  else()
    add_dependencies(ardrone-core-tests ${name})
  endif()
  target_compile_definitions(${name} PRIVATE
    ARDRONE_TEST_FIXTURES_DIR="${ARDRONE_TESTS_DIR}/fixtures"
    ARDRONE_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
    ARDRONE_FLIGHT_DATA_DIR="${ARDRONE_SHARED_DIR}/flight-data"
    ARDRONE_CLI_EXECUTABLE="$<TARGET_FILE:ardrone-lab>")
  if(family STREQUAL "gui")
    target_precompile_headers(${name} REUSE_FROM ardrone_widgets)
  else()
    target_precompile_headers(${name} REUSE_FROM ardrone_core)
  endif()
  ardrone_set_warnings(${name})

  set(tmpdir ${ARDRONE_TESTS_BINARY_DIR}/tmp/${name})
  file(MAKE_DIRECTORY ${tmpdir})
  add_test(NAME ${name} COMMAND ${name})
  set(environment "QT_QPA_PLATFORM=offscreen;TMPDIR=${tmpdir}")
  set(timeout 600)
  if(ARG_LONG_FUNCTIONS)
    list(APPEND environment "QTEST_FUNCTION_TIMEOUT=900000")
    set(timeout 1200)
    set_tests_properties(${name} PROPERTIES COST 1000)
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${environment}" LABELS "${labels}" TIMEOUT ${timeout})
endfunction()
set(ARDRONE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(ARDRONE_TESTS_BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(core/common)
add_subdirectory(core/emulator)
add_subdirectory(core/experiment)
add_subdirectory(core/flightdata)
add_subdirectory(core/flight)
add_subdirectory(core/height)
add_subdirectory(core/ident)
add_subdirectory(core/io)
add_subdirectory(core/lti)
add_subdirectory(core/model)
add_subdirectory(core/protocol)
add_subdirectory(core/rlocus)
add_subdirectory(core/sim)
add_subdirectory(core/workspace)
add_subdirectory(widgets)
add_subdirectory(widgets/panels)
add_subdirectory(app)
add_subdirectory(fixtures)
add_subdirectory(screenshots)
add_subdirectory(structure)
add_subdirectory(robustness)
