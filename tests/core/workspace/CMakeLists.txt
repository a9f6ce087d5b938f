# Workspace files (.ardrone-lab.json): round trips, validation, atomic save, relative paths.
ardrone_add_qtest(test_workspace SOURCES test_workspace.cpp)
# Identification results in workspace files: every bit kept, paths, validation by field path,
# what changed since they were computed.
ardrone_add_qtest(test_workspace_identification SOURCES test_workspace_identification.cpp)
