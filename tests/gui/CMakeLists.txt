# Screenshot helper for tests/gui/screenshots.sh: opens the workbench window and saves one PNG
# per panel (not a CTest test: it needs a real X server, see the script).
add_executable(ardrone-screenshots screenshots_main.cpp)
target_link_libraries(ardrone-screenshots PRIVATE ardrone_app)
ardrone_set_warnings(ardrone-screenshots)
