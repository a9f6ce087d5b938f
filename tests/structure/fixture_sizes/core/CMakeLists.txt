# fixture
set(ARDRONE_CORE_SOURCES
  demo/long_function.cpp)
