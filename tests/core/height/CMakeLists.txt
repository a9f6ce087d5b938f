ardrone_add_qtest(test_height SOURCES test_height.cpp)
# What the Height control panel shows: step curves against closed forms, characteristics.
ardrone_add_qtest(test_scheme_response SOURCES test_scheme_response.cpp)
