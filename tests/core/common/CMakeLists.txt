# The one formatter of numbers and its rounding counterparts.
ardrone_add_qtest(test_format SOURCES test_format.cpp)
