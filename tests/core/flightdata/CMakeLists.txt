# Flight-data files: MAT (v5, v7.3) and CSV readers/writers, bad input, flight windows,
# the crash-safe recorder, and the four real flights (skipped without the shared folder).
ardrone_add_qtest(test_io SOURCES test_io.cpp)
# FlightRecord has a field named `signals`, which Qt's keyword macro would rewrite.
target_compile_definitions(test_io PRIVATE QT_NO_KEYWORDS)
# ... which also changes the Qt headers: the family's precompiled header does not fit.
set_target_properties(test_io PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
