# Installs the build into a scratch prefix and checks that the program, its data, desktop entry,
# metainfo, MIME type and icons are where desktops look for them, and that the program runs.
# cmake -DBUILD_DIR=... -DPREFIX=... -DAPP_ID=... -DVERSION=... -DEXPECT_ICON_PNG=ON|OFF -P this
foreach(variable BUILD_DIR PREFIX APP_ID VERSION)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "check_install.cmake: -D${variable}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE result OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result}): ${errors}")
endif()
set(expected
    bin/ardrone-lab
    bin/ardrone-mat-copy
    share/ardrone-lab/ardrone2-indoor-hull.json
    share/ardrone-lab/inner-loop-osc.json
    share/ardrone-lab/inner-loop-osc-mode2.json
    share/applications/${APP_ID}.desktop
    share/metainfo/${APP_ID}.metainfo.xml
    share/mime/packages/${APP_ID}.xml
    share/icons/hicolor/scalable/apps/${APP_ID}.svg)
if(EXPECT_ICON_PNG)
  list(APPEND expected share/icons/hicolor/256x256/apps/${APP_ID}.png)
endif()
foreach(file ${expected})
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "not installed: ${PREFIX}/${file}")
  endif()
endforeach()
# The desktop entry names the installed icon and program.
file(READ ${PREFIX}/share/applications/${APP_ID}.desktop desktop)
if(NOT desktop MATCHES "\nIcon=${APP_ID}\n" OR NOT desktop MATCHES "\nExec=ardrone-lab")
  message(FATAL_ERROR "the desktop entry does not name Icon=${APP_ID} and Exec=ardrone-lab")
endif()
# TryExec is a bare program (a field code there hides the entry); Exec takes the workspace file
# a double-click passes, for the MIME type it declares.
if(NOT desktop MATCHES "\nTryExec=ardrone-lab\n" OR NOT desktop MATCHES "\nExec=ardrone-lab %f\n"
   OR NOT desktop MATCHES "\nMimeType=application/x-ardrone-lab-workspace;\n")
  message(FATAL_ERROR "the desktop entry needs TryExec=ardrone-lab, Exec=ardrone-lab %f and "
                      "MimeType=application/x-ardrone-lab-workspace;")
endif()
execute_process(COMMAND ${PREFIX}/bin/ardrone-lab --version RESULT_VARIABLE result
                OUTPUT_VARIABLE output)
if(NOT result EQUAL 0 OR NOT output MATCHES "ardrone-lab ${VERSION}")
  message(FATAL_ERROR "installed ardrone-lab --version: exit ${result}, output '${output}'")
endif()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "installed layout complete under ${PREFIX}")
