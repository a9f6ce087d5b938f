# Flight-data files: MAT (v5, v7.3) and CSV readers/writers, bad input, flight windows,
# the crash-safe recorder, and the four real flights (skipped without the shared folder).
ardrone_add_qtest(test_io SOURCES test_io.cpp)
# FlightRecord has a field named `signals`, which Qt's keyword macro would rewrite.
target_compile_definitions(test_io PRIVATE QT_NO_KEYWORDS)
# ... which also changes the Qt headers: the family's precompiled header does not fit.
set_target_properties(test_io PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
# Workspace files (.ardrone-lab.json): round trips, validation, atomic save, relative paths.
ardrone_add_qtest(test_workspace SOURCES test_workspace.cpp)
# The one CSV writer: RFC 4180 quoting, shortest round-trip numbers, NaN and infinities.
ardrone_add_qtest(test_csv_writer SOURCES test_csv_writer.cpp)
# Identification results in workspace files: every bit kept, paths, validation by field path,
# what changed since they were computed.
ardrone_add_qtest(test_workspace_identification SOURCES test_workspace_identification.cpp)
