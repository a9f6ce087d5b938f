// Fixture: not listed in core/CMakeLists.txt.
