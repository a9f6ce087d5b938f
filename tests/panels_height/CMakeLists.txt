# Height control panel driven offscreen; also saves screenshots to /tmp/height-panel*.png.
ardrone_add_qtest(test_height_panel SOURCES test_height_panel.cpp LIBS ardrone_widgets)
