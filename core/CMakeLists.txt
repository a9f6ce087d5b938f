# The Qt-free core: C++17, Eigen, matio, nlohmann/json. One folder per feature.
file(GLOB_RECURSE ARDRONE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE ARDRONE_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(ardrone_core STATIC ${ARDRONE_CORE_SOURCES} ${ARDRONE_CORE_HEADERS})
ardrone_layer_include_dirs(ardrone_core core)
target_link_libraries(ardrone_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::MATIO)
set_target_properties(ardrone_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_precompile_headers(ardrone_core PRIVATE ${ARDRONE_PCH_CORE})
ardrone_set_warnings(ardrone_core)
