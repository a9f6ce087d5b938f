# Qt widgets on QCustomPlot: plots and panels. No numerics here; they call ardrone_core.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE ARDRONE_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE ARDRONE_WIDGETS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(ardrone_widgets STATIC ${ARDRONE_WIDGETS_SOURCES} ${ARDRONE_WIDGETS_HEADERS})
ardrone_layer_include_dirs(ardrone_widgets widgets)
target_link_libraries(ardrone_widgets PUBLIC ardrone_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                                             Qt6::Concurrent QCustomPlotQt6::QCustomPlotQt6)
# The Qt family's precompiled header; app/ and the GUI tests reuse it.
target_precompile_headers(ardrone_widgets PRIVATE ${ARDRONE_PCH_QT})
ardrone_set_warnings(ardrone_widgets)
