# The executable: main window (hosts panels only), command line, headless report, emulator.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE ARDRONE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE ARDRONE_APP_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM ARDRONE_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Everything but main() in a library so GUI and end-to-end tests can link it.
# The icons (resources.qrc) live in the library too: the GUI tests show the same window.
add_library(ardrone_app STATIC ${ARDRONE_APP_SOURCES} ${ARDRONE_APP_HEADERS}
  ${CMAKE_SOURCE_DIR}/resources/resources.qrc)
ardrone_layer_include_dirs(ardrone_app app)
target_link_libraries(ardrone_app PUBLIC ardrone_widgets Qt6::Network)
target_compile_definitions(ardrone_app PUBLIC ARDRONE_VERSION="${PROJECT_VERSION}")
target_precompile_headers(ardrone_app REUSE_FROM ardrone_widgets)
ardrone_set_warnings(ardrone_app)

add_executable(ardrone-lab main.cpp)
target_link_libraries(ardrone-lab PRIVATE ardrone_app)
ardrone_set_warnings(ardrone-lab)
# Installed layout (packaging/ adds the desktop entry, metainfo and icons): bin/ardrone-lab and
# share/ardrone-lab/ with the parameter file.
include(GNUInstallDirs)
install(TARGETS ardrone-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/data/ardrone2-indoor-hull.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ardrone-lab)
