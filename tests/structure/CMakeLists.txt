# Include layering core <- widgets <- app (no Qt in core/), checked on the sources; the second
# test runs the same check on a fixture with three upward includes and a folder cycle and expects
# it to find them.
set(ARDRONE_CHECK_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
add_test(NAME structure_include_layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${ARDRONE_CHECK_INCLUDES})
add_test(NAME structure_detects_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture_upward
                 -P ${ARDRONE_CHECK_INCLUDES})
# Passes only when the check fails counting all four: three upward includes and one folder cycle
# (the exit status alone could be any error).
set_tests_properties(structure_detects_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "4 upward includes or folder cycles under")
set_tests_properties(structure_include_layering structure_detects_upward_include
                     PROPERTIES LABELS structure)

# Sources listed in their CMakeLists.txt, files <= 800 lines (or a reason in the header), functions
# <= 150 lines; the fixture breaks all three rules (with a file limit of 150 lines) and must be
# caught three times.
set(ARDRONE_CHECK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/check_sources.sh)
add_test(NAME structure_source_rules COMMAND bash ${ARDRONE_CHECK_SOURCES} ${CMAKE_SOURCE_DIR})
add_test(NAME structure_detects_source_breaches
         COMMAND ${CMAKE_COMMAND} -E env MAX_FILE=150
                 bash ${ARDRONE_CHECK_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fixture_sizes)
set_tests_properties(structure_detects_source_breaches PROPERTIES
                     PASS_REGULAR_EXPRESSION "3 breaches of the source rules under")
set_tests_properties(structure_source_rules structure_detects_source_breaches
                     PROPERTIES LABELS structure)
