# Identification: output-error transfer functions, grey-box closed loops, residuals, real flights.
ardrone_add_qtest(test_ident SOURCES test_ident.cpp)
ardrone_add_qtest(test_fit_quality SOURCES test_fit_quality.cpp)
ardrone_add_qtest(test_structure_search SOURCES test_structure_search.cpp)
ardrone_add_qtest(test_parameter_equality SOURCES test_parameter_equality.cpp)
ardrone_add_qtest(test_greybox_osc SOURCES test_greybox_osc.cpp)
# Five synthetic 24-start fits in one function: 183-309 s under the sanitizers.
ardrone_add_qtest(test_greybox_mode2 SOURCES test_greybox_mode2.cpp LONG_FUNCTIONS)
ardrone_add_qtest(test_identified_plant SOURCES test_identified_plant.cpp)
ardrone_add_qtest(test_altimeter_dead_band SOURCES test_altimeter_dead_band.cpp)
