# The panels driven offscreen (QT_QPA_PLATFORM=offscreen is set by ardrone_add_qtest).
# Experiments and Identification panels; each saves screenshots into a temporary folder.
ardrone_add_qtest(test_experiment_panels SOURCES test_experiment_panels.cpp)
# Height control panel.
ardrone_add_qtest(test_height_panel SOURCES test_height_panel.cpp)
# Root-locus panel: workspace round trip, userEdited, pole-zero map.
ardrone_add_qtest(test_rlocus_panel SOURCES test_rlocus_panel.cpp)
# Flights read off the GUI thread: a damaged 50 MB file loads without stalling the event loop.
ardrone_add_qtest(test_flight_files_gui SOURCES test_flight_files_gui.cpp)
