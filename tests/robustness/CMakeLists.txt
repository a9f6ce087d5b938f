# Bad-input probes (issue 13): ardrone-lab run as a child process on extreme options, odd files,
# full disks and device files; each asserts the exit code, the one-line message naming the input,
# a wall-time limit (the harness kills a hang) and, where it matters, peak memory and the output
# folder's contents. Label: robustness. One file per class of failure.
file(GLOB ARDRONE_PROBES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/probe_*.cpp)
foreach(source ${ARDRONE_PROBES})
  get_filename_component(name ${source} NAME_WE)
  ardrone_add_qtest(${name} SOURCES ${source} probe.h LABELS robustness)
  add_dependencies(${name} ardrone-lab)
endforeach()
