# Include layering core <- widgets <- app (no Qt in core/), checked on the sources; the second
# test runs the same check on a fixture with three upward includes and expects it to find them.
set(ARDRONE_CHECK_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
add_test(NAME structure_include_layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${ARDRONE_CHECK_INCLUDES})
add_test(NAME structure_detects_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture_upward
                 -P ${ARDRONE_CHECK_INCLUDES})
# Passes only when the check fails counting all three (the exit status alone could be any error).
set_tests_properties(structure_detects_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "3 upward includes under")
set_tests_properties(structure_include_layering structure_detects_upward_include
                     PROPERTIES LABELS structure)
