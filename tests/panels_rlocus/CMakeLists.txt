# Root-locus panel: workspace round trip, userEdited, pole-zero map (offscreen).
ardrone_add_qtest(test_rlocus_panel SOURCES test_rlocus_panel.cpp LIBS ardrone_app)
