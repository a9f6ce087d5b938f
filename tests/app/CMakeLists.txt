# Command-line tests: test_cli.cpp for the front end, test_cli_<command>.cpp for each command.
ardrone_add_qtest(test_cli SOURCES test_cli.cpp LIBS ardrone_app)
file(GLOB ARDRONE_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_*.cpp)
foreach(source ${ARDRONE_CLI_TESTS})
  get_filename_component(name ${source} NAME_WE)
  ardrone_add_qtest(${name} SOURCES ${source} LIBS ardrone_app)
endforeach()
# Workspace files in the main window: save/reopen, undo/redo, modified flag, autosave.
ardrone_add_qtest(test_workspace_gui SOURCES test_workspace_gui.cpp LIBS ardrone_app)
# File > Write lab report: the session's settings reach the report; cancel leaves nothing.
ardrone_add_qtest(test_lab_report_gui SOURCES test_lab_report_gui.cpp LIBS ardrone_app)
ardrone_add_qtest(test_script_export_gui SOURCES test_script_export_gui.cpp LIBS ardrone_app)
# Legends never cover data in the report's figures (the course's flights, tf:2,1,delay).
ardrone_add_qtest(test_report_legends_gui SOURCES test_report_legends_gui.cpp LIBS ardrone_app
                  LABELS slow)
set_tests_properties(test_report_legends_gui PROPERTIES TIMEOUT 1800)
# The Live drone panel against the built-in emulator.
ardrone_add_qtest(test_live_panel_gui SOURCES test_live_panel_gui.cpp LIBS ardrone_app)
# One number, one source: every number each panel shows, in sampled states, against the
# command line's --json (the course's flights for Experiments and Identification).
ardrone_add_qtest(test_panel_numbers_gui SOURCES test_panel_numbers_gui.cpp LIBS ardrone_app
                  LABELS slow)
# Typed values are kept: every numeric field of every panel, values typed and read back.
ardrone_add_qtest(test_typed_values_gui SOURCES test_typed_values_gui.cpp LIBS ardrone_app)
# Keyboard shortcuts: none ambiguous, Help > Keyboard shortcuts lists them.
ardrone_add_qtest(test_shortcuts_gui SOURCES test_shortcuts_gui.cpp LIBS ardrone_app)
# Side panels: the wheel without focus changes no control, a failed load is shown in view and
# marks nothing modified, one colour per gain in every panel.
ardrone_add_qtest(test_side_panels_gui SOURCES test_side_panels_gui.cpp LIBS ardrone_app)
# Light and dark theme: every text colour role and message colour at least 4.5:1 (WCAG AA).
ardrone_add_qtest(test_theme_contrast_gui SOURCES test_theme_contrast_gui.cpp LIBS ardrone_app)
# These fly the emulator over real sockets against the wall clock (the link's logic is tested in
# simulated time in tests/core/flight); the GUI one blocks its GUI thread for 3 s on purpose and
# measures the command stream's timing, so they run alone.
set_tests_properties(test_cli_fly test_live_panel_gui PROPERTIES RUN_SERIAL TRUE)
# A third-party client written from the protocol notes only (Python 3 standard library) flies
# `ardrone-lab emulate` on free loopback ports: handshake, take-off, com watchdog, landing (~12 s).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME protocol_client
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/protocol_client.py
                   $<TARGET_FILE:ardrone-lab>)
  file(MAKE_DIRECTORY ${ARDRONE_TESTS_BINARY_DIR}/tmp/protocol_client)
  set_tests_properties(protocol_client PROPERTIES LABELS slow TIMEOUT 60
                       ENVIRONMENT "TMPDIR=${ARDRONE_TESTS_BINARY_DIR}/tmp/protocol_client")
else()
  message(STATUS "Python 3 not found: the protocol_client test is not registered")
endif()
# Identification results saved with the workspace and shown at once on reopening (the course's
# flights, inner-loop), marked out of date when the inputs change; the structure box's words.
ardrone_add_qtest(test_identification_workspace_gui SOURCES test_identification_workspace_gui.cpp
                  LIBS ardrone_app)
# `ardrone-lab script`: the exported MATLAB/Octave script of the four flights runs in GNU Octave
# (package control) and agrees with the workbench (packaging/install-deps.sh --with-octave).
ardrone_add_qtest(test_script_octave SOURCES test_script_octave.cpp LIBS ardrone_app LABELS octave)
# Section 3.3 of the exported script alone: the identification refitted in GNU Octave agrees
# with the workbench's (inner-loop on the four flights, inner-loop:zero in a custom window, tf:2,0).
ardrone_add_qtest(test_script_identification_octave SOURCES test_script_identification_octave.cpp
                  LIBS ardrone_app LABELS octave)
# The commands under the report's tables are run by the test: the program must be there.
add_dependencies(test_cli_report_evidence ardrone-lab)
# report.tex compiled with pdflatex (packaging/install-deps.sh --with-tex): default,
# --discussion and --cover on the course's flights.
ardrone_add_qtest(test_report_latex SOURCES test_report_latex.cpp LIBS ardrone_app LABELS tex)
