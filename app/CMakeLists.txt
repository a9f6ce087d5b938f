# The executable: main window (hosts panels only), command line, headless report, emulator.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
# Listed, not globbed: a new file is added here on purpose.
set(ARDRONE_APP_SOURCES
  cli/cli_args.cpp cli/cli_args.h cli/cli_values.cpp cli/cli_values.h cli/command_compare.cpp
  cli/command_data.cpp
  cli/command_emulate.cpp cli/command_fly.cpp cli/command_identify.cpp cli/command_model.cpp
  cli/command_report.cpp cli/quiet_output.cpp cli/quiet_output.h
  cli/command_rlocus.cpp cli/command_simulate.cpp cli/command_step.cpp cli/commands.cpp
  cli/command_script.cpp cli/commands.h cli/report_settings.cpp cli/report_settings.h
  emulator/emulator_dynamics.cpp emulator/emulator_dynamics.h
  emulator/emulator_server.cpp emulator/emulator_server.h
  gui/lab_report_dialog.cpp gui/lab_report_dialog.h gui/live_panel.cpp gui/live_panel.h
  gui/live_trace.cpp gui/live_trace.h
  gui/script_export.cpp gui/script_export.h
  gui/main_window.cpp gui/main_window.h gui/preferences_dialog.cpp gui/preferences_dialog.h
  gui/screen_fit.h gui/screenshots.cpp gui/screenshots.h gui/start_here.cpp gui/start_here.h
  gui/shortcuts.cpp
  gui/shortcuts.h gui/theme.cpp gui/theme.h gui/workspace_binding.cpp gui/workspace_binding.h
  gui/workspace_controller.cpp
  gui/workspace_controller.h gui/workspace_reader.cpp gui/workspace_reader.h
  link/flight_session.cpp link/flight_session.h link/flight_worker.cpp link/flight_worker.h
  link/real_time.cpp link/real_time.h link/udp_ports.cpp link/udp_ports.h
  report/report_builder.cpp report/report_builder.h report/report_cover.cpp
  report/report_cover.h report/report_document.cpp report/report_document.h
  report/report_evidence.cpp report/report_evidence.h report/report_figures.cpp
  report/report_figures.h report/report_identification_jobs.cpp
  report/report_identification_jobs.h report/report_latex.cpp report/report_latex.h
  report/report_search_cache.cpp report/report_search_cache.h
  report/report_sink.h
  report/report_layout.h report/report_part.h report/report_part_experiments.cpp
  report/report_part_height.cpp report/report_part_identification.cpp
  report/report_output.cpp report/report_output.h report/report_part_model.cpp
  report/report_plots.cpp report/report_plots.h
  report/report_table.cpp report/report_table.h report/report_text.cpp report/report_text.h
  report/report_writer.cpp report/report_writer.h
  script/script_builder.cpp script/script_builder.h script/script_comparison.cpp
  script/script_comparison.h script/script_functions.cpp script/script_functions.h
  script/script_identification.cpp script/script_identification.h
  script/script_identification_functions.cpp script/script_text.cpp script/script_text.h
  script/script_workspace.cpp)
# Everything but main() in a library so GUI and end-to-end tests can link it.
# The icons (resources.qrc) live in the library too: the GUI tests show the same window.
add_library(ardrone_app STATIC ${ARDRONE_APP_SOURCES}
  ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
ardrone_layer_include_dirs(ardrone_app app)
target_link_libraries(ardrone_app PUBLIC ardrone_widgets Qt6::Network PRIVATE qpdf::libqpdf)
target_compile_definitions(ardrone_app PUBLIC ARDRONE_VERSION="${PROJECT_VERSION}")
# The emulator's default model in the source tree, where an uninstalled build finds it (on the
# one file that needs it: the other sources keep their flags).
set_source_files_properties(emulator/emulator_dynamics.cpp PROPERTIES
  COMPILE_DEFINITIONS ARDRONE_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
target_precompile_headers(ardrone_app REUSE_FROM ardrone_widgets)
ardrone_set_warnings(ardrone_app)

add_executable(ardrone-lab main.cpp)
target_link_libraries(ardrone-lab PRIVATE ardrone_app)
ardrone_set_warnings(ardrone-lab)
# Installed layout (packaging/ adds the desktop entry, metainfo and icons): bin/ardrone-lab and
# share/ardrone-lab/ with the parameter file and the emulator's model (emulator_dynamics.h).
include(GNUInstallDirs)
install(TARGETS ardrone-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/data/ardrone2-indoor-hull.json
              ${CMAKE_SOURCE_DIR}/data/inner-loop-osc.json
              ${CMAKE_SOURCE_DIR}/data/inner-loop-osc-mode2.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ardrone-lab)
