# Not a test: the screenshot tool behind tests/screenshots/screenshots.sh (README pictures).
# ardrone-screenshots opens the workbench window and saves one PNG per panel; it needs a real
# X server (the script starts Xvfb), so CTest does not run it.
add_executable(ardrone-screenshots screenshots_main.cpp)
target_link_libraries(ardrone-screenshots PRIVATE ardrone_app)
target_precompile_headers(ardrone-screenshots REUSE_FROM ardrone_widgets)
ardrone_set_warnings(ardrone-screenshots)
