ardrone_add_qtest(test_height SOURCES test_height.cpp)
# What the Height control panel shows: step curves against closed forms, characteristics.
ardrone_add_qtest(test_scheme_response SOURCES test_scheme_response.cpp)
# The closed-loop figures every view shows (core/height/loop_step.h): formulas, the exact delay
# against an Euler simulation, a slow loop.
ardrone_add_qtest(test_loop_step SOURCES test_loop_step.cpp)
