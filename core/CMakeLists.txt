# The Qt-free core: C++17, Eigen, matio, nlohmann/json. One folder per feature.
# Listed, not globbed: a new file is added here on purpose.
set(ARDRONE_CORE_SOURCES
  common/decimal.cpp common/decimal.h common/error.h common/json_eigen.h common/json_file.cpp
  common/utf8.cpp common/utf8.h
  common/json_file.h common/progress.h
  emulator/altimeter.cpp emulator/altimeter.h emulator/command_senders.cpp emulator/command_senders.h
  emulator/drone_emulator.cpp emulator/drone_emulator.h emulator/emulator_station.cpp
  emulator/flight_likeness.cpp emulator/flight_likeness.h
  emulator/emulator_station.h emulator/vertical_plant.cpp emulator/vertical_plant.h
  flight/command_follow_up.cpp flight/command_follow_up.h flight/drone_status.cpp
  flight/drone_status.h
  flight/flight_engine.cpp flight/flight_engine.h flight/flight_summary.cpp flight/flight_summary.h
  flight/link_session.cpp flight/link_session.h flight/link_types.h
  flight/recording_outputs.cpp flight/recording_outputs.h flight/tick_timing.cpp
  flight/tick_timing.h
  experiment/experiment_json.cpp experiment/experiment_json.h experiment/flight_comparison.cpp
  experiment/flight_comparison.h experiment/step_experiments.cpp experiment/step_experiments.h
  height/height_control.cpp height/height_control.h height/height_loops.cpp height/height_loops.h
  height/kit_loop.cpp height/kit_loop.h height/locus_ranges.h height/loop_step.cpp
  height/loop_step.h height/pole_zero_map.cpp
  height/pole_zero_map.h height/scheme_response.cpp height/scheme_response.h
  ident/flight_data.cpp ident/flight_data.h ident/greybox.cpp ident/greybox.h
  ident/fit_quality.cpp ident/fit_quality.h ident/structure_search.cpp ident/structure_search.h ident/parameter_equality.cpp ident/parameter_equality.h ident/identification.cpp ident/identification.h ident/levenberg_marquardt.cpp
  ident/levenberg_marquardt.h ident/residual_analysis.cpp ident/residual_analysis.h
  ident/tf_estimation.cpp ident/tf_estimation.h
  ident/greybox_plant.cpp ident/greybox_structures.cpp ident/greybox_structures.h
  ident/identified_plant.cpp ident/identified_plant.h
  ident/altimeter_dead_band.cpp ident/altimeter_dead_band.h
  ident/navdata_repeats.cpp ident/navdata_repeats.h ident/parallel_work.cpp ident/parallel_work.h
  flightdata/flight_csv.cpp flightdata/flight_file.cpp flightdata/flight_file.h
  flightdata/flight_plausibility.cpp
  flightdata/flight_window.cpp flightdata/flight_window.h flightdata/recording_writer.cpp
  flightdata/recording_writer.h
  io/csv_writer.cpp io/csv_writer.h
  live/height_experiment.cpp live/height_experiment.h
  lti/balance.h lti/delayed_feedback.cpp lti/delayed_feedback.h lti/discretize.cpp
  lti/discretize.h lti/frequency_response.cpp lti/frequency_response.h lti/horner.h lti/pade.cpp
  lti/pade.h lti/polynomial.cpp lti/polynomial.h lti/polynomial_roots.cpp lti/state_space.cpp
  lti/state_space.h lti/step_info.cpp lti/step_info.h lti/time_response.cpp lti/time_response.h
  lti/transfer_function.cpp lti/transfer_function.h
  model/dynamics.cpp model/dynamics.h model/equilibrium.cpp model/equilibrium.h
  model/flatness.cpp model/flatness.h model/forces.cpp model/forces.h model/integration.cpp
  model/integration.h model/integration_detail.h model/kinematics.cpp model/kinematics.h
  model/linearization.cpp model/linearization.h model/parameters.cpp model/parameters.h
  model/symbolic_model.cpp model/symbolic_model.h model/transfer_functions.cpp
  model/transfer_functions.h
  protocol/at_commands.cpp protocol/at_commands.h protocol/byte_order.h protocol/drone_defaults.h
  protocol/navdata.cpp protocol/navdata.h
  rlocus/aberth.cpp rlocus/aberth.h rlocus/assignment.cpp rlocus/assignment.h
  rlocus/delay_locus.cpp rlocus/delay_locus.h rlocus/locus_json.cpp rlocus/locus_json.h
  rlocus/locus_math.cpp rlocus/locus_math.h
  rlocus/root_locus.cpp rlocus/root_locus.h
  sim/hover_simulation.cpp sim/hover_simulation.h sim/nonlinear_plant.cpp sim/nonlinear_plant.h
  sim/limited_plant.cpp sim/limited_plant.h sim/sampled_loop.cpp sim/sampled_loop.h
  workspace/workspace.cpp workspace/workspace.h workspace/workspace_identification.cpp
  workspace/workspace_identification.h workspace/workspace_identification_changes.cpp
  workspace/workspace_section.cpp workspace/workspace_section.h workspace/workspace_views.cpp
  workspace/workspace_views.h)
# matio access shared by the library and the helper program ardrone-mat-copy, which reads every
# MAT file in a process of its own (flightdata/mat_file.h): compiled once, linked into both.
add_library(ardrone_core_mat OBJECT common/format.cpp common/format.h common/input_file.cpp
            common/input_file.h flightdata/mat_copy.cpp flightdata/mat_copy.h
            flightdata/mat_file.cpp flightdata/mat_file.h flightdata/mat_integrity.cpp
            io/output_file.cpp io/output_file.h)
ardrone_layer_include_dirs(ardrone_core_mat core)
# zlib: the integrity check of compressed MAT variables (flightdata/mat_integrity.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(ardrone_core_mat PUBLIC Eigen3::Eigen PkgConfig::MATIO ZLIB::ZLIB)
set_target_properties(ardrone_core_mat PROPERTIES POSITION_INDEPENDENT_CODE ON)
ardrone_set_warnings(ardrone_core_mat)

add_executable(ardrone-mat-copy tools/mat_copy_main.cpp)
target_link_libraries(ardrone-mat-copy PRIVATE ardrone_core_mat)
ardrone_set_warnings(ardrone-mat-copy)
include(GNUInstallDirs)
# Beside bin/ardrone-lab, where the library looks for it (/proc/self/exe's folder).
install(TARGETS ardrone-mat-copy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_library(ardrone_core STATIC ${ARDRONE_CORE_SOURCES})
target_link_libraries(ardrone_core PUBLIC ardrone_core_mat)
# Every program that links the library reads MAT files through the helper: build it first.
add_dependencies(ardrone_core ardrone-mat-copy)
ardrone_layer_include_dirs(ardrone_core core)
target_link_libraries(ardrone_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::MATIO)
# std::thread: the identification runs its candidates and folds side by side.
find_package(Threads REQUIRED)
target_link_libraries(ardrone_core PUBLIC Threads::Threads)
set_target_properties(ardrone_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_precompile_headers(ardrone_core PRIVATE ${ARDRONE_PCH_CORE})
ardrone_set_warnings(ardrone_core)
