# Widgets and panels, driven offscreen (QT_QPA_PLATFORM=offscreen is set by ardrone_add_qtest).
ardrone_add_qtest(test_widgets SOURCES test_widgets.cpp LIBS ardrone_app)
# Legends never cover data: every plot of every panel at two window sizes; legend clicks.
ardrone_add_qtest(test_legend_coverage_gui SOURCES test_legend_coverage_gui.cpp LABELS slow)
set_tests_properties(test_legend_coverage_gui PROPERTIES TIMEOUT 1800)
# Exports (file names, titles without window hints, one dialog with CSV), number formats, narrow
# plots and tables (elided with tooltips), report table line breaks.
ardrone_add_qtest(test_plot_exports SOURCES test_plot_exports.cpp)
