# Packaging: desktop entry, AppStream metainfo, MIME type and icons installed beside the program
# (app/CMakeLists.txt installs bin/ardrone-lab and its data), and a CPack Debian package.
# How to build the package: packaging/README.md.
include(GNUInstallDirs)

# Reverse-DNS id: names the desktop entry, the metainfo, the icon and the AppStream component.
set(ARDRONE_APP_ID "io.github.ardronelab.Workbench")
set(ARDRONE_HOMEPAGE_URL "https://github.com/ardronelab/workbench" CACHE STRING
    "Homepage written into the AppStream metainfo and the Debian package")
set(ARDRONE_SCREENSHOT_BASE_URL
    "https://raw.githubusercontent.com/ardronelab/workbench/main/resources/screenshots" CACHE STRING
    "Public URL of resources/screenshots/ (AppStream screenshots must be web addresses)")
# SPDX id of the program's licence; the repository has no licence file yet.
set(ARDRONE_PROJECT_LICENSE "LicenseRef-proprietary" CACHE STRING
    "SPDX licence expression of the project (AppStream project_license)")
set(ARDRONE_RELEASE_DATE "2026-12-12") # of PROJECT_VERSION, for the AppStream <release>

set(ARDRONE_PACKAGING_OUT ${CMAKE_CURRENT_BINARY_DIR}/share)
configure_file(${ARDRONE_APP_ID}.desktop.in ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.desktop @ONLY)
configure_file(${ARDRONE_APP_ID}.metainfo.xml.in
               ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.metainfo.xml @ONLY)
set(ARDRONE_ICON_SVG ${CMAKE_SOURCE_DIR}/resources/icons/ardrone-lab.svg)

install(FILES ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${ARDRONE_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${ARDRONE_APP_ID}.xml)
install(FILES ${ARDRONE_ICON_SVG} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${ARDRONE_APP_ID}.svg)

# A 256x256 PNG icon for desktops without SVG icons, rendered only when rsvg-convert
# (Debian: librsvg2-bin) is there; it is not a build dependency.
find_program(ARDRONE_RSVG_CONVERT rsvg-convert)
set(ARDRONE_ICON_PNG_SIZE 256) # [px]
if(ARDRONE_RSVG_CONVERT)
  set(ARDRONE_ICON_PNG ${CMAKE_CURRENT_BINARY_DIR}/icons/${ARDRONE_APP_ID}.png)
  add_custom_command(
    OUTPUT ${ARDRONE_ICON_PNG}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons
    COMMAND ${ARDRONE_RSVG_CONVERT} -w ${ARDRONE_ICON_PNG_SIZE} -h ${ARDRONE_ICON_PNG_SIZE}
            -o ${ARDRONE_ICON_PNG} ${ARDRONE_ICON_SVG}
    DEPENDS ${ARDRONE_ICON_SVG}
    COMMENT "Rendering the ${ARDRONE_ICON_PNG_SIZE}x${ARDRONE_ICON_PNG_SIZE} icon")
  add_custom_target(ardrone-icon-png ALL DEPENDS ${ARDRONE_ICON_PNG})
  # Built with the program, so `cmake --build --target ardrone-lab` then cpack finds it.
  add_dependencies(ardrone-lab ardrone-icon-png)
  install(FILES ${ARDRONE_ICON_PNG}
          DESTINATION
            ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${ARDRONE_ICON_PNG_SIZE}x${ARDRONE_ICON_PNG_SIZE}/apps)
  set(ARDRONE_EXPECT_ICON_PNG ON)
else()
  message(STATUS "rsvg-convert not found: the package gets the SVG icon only")
  set(ARDRONE_EXPECT_ICON_PNG OFF)
endif()

# Validation of the metadata (label "packaging"); each test only exists when its tool does
# (packaging/install-deps.sh installs both), so a missing tool cannot pass silently: in CI
# (environment CI=true) a missing tool stops the configuration.
if(BUILD_TESTING)
  function(ardrone_packaging_tool variable program debian_package test)
    find_program(${variable} ${program})
    if(NOT ${variable})
      if("$ENV{CI}" STREQUAL "true")
        message(SEND_ERROR "${program} not found (Debian: ${debian_package}): CI needs ${test}")
      else()
        message(STATUS "${program} not found (Debian: ${debian_package}): test ${test} not added")
      endif()
    endif()
  endfunction()
  ardrone_packaging_tool(ARDRONE_DESKTOP_FILE_VALIDATE desktop-file-validate desktop-file-utils
                         packaging_desktop_entry)
  if(ARDRONE_DESKTOP_FILE_VALIDATE)
    add_test(NAME packaging_desktop_entry
             COMMAND ${ARDRONE_DESKTOP_FILE_VALIDATE}
                     ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.desktop)
    # desktop-file-validate exits 0 on hints; it prints "error:" or "warning:" for real problems.
    set_tests_properties(packaging_desktop_entry PROPERTIES FAIL_REGULAR_EXPRESSION
                                                            "error:;warning:")
  endif()
  ardrone_packaging_tool(ARDRONE_APPSTREAMCLI appstreamcli appstream packaging_metainfo)
  if(ARDRONE_APPSTREAMCLI)
    add_test(NAME packaging_metainfo
             COMMAND ${ARDRONE_APPSTREAMCLI} validate --no-net --pedantic
                     ${ARDRONE_PACKAGING_OUT}/${ARDRONE_APP_ID}.metainfo.xml)
  endif()
  # cmake --install into a scratch prefix puts every file where desktops look for it.
  add_test(NAME packaging_install_layout
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-check -DAPP_ID=${ARDRONE_APP_ID}
                   -DVERSION=${PROJECT_VERSION} -DEXPECT_ICON_PNG=${ARDRONE_EXPECT_ICON_PNG}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
  get_property(ardrone_packaging_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${ardrone_packaging_tests} PROPERTIES LABELS packaging)
endif()

# ---------------------------------------------------------------- CPack: Debian package
# CPack (and `make install`) would otherwise first build every target, the ~40 test programs
# included; the package only holds the program. `deb` builds the program, then the package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON CACHE BOOL
    "install and package do not build all targets first (build ardrone-lab, or use target deb)")
add_custom_target(deb
  COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config ${CMAKE_BINARY_DIR}/CPackConfig.cmake
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Building the Debian package"
  VERBATIM)
add_dependencies(deb ardrone-lab)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ardrone-lab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "AR.Drone Lab Workbench")
set(CPACK_PACKAGE_CONTACT "AR.Drone Lab Workbench maintainers" CACHE STRING
    "Maintainer of the Debian package: \"Name <email>\" (no address is known yet)")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_HOMEPAGE_URL ${ARDRONE_HOMEPAGE_URL})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # ardrone-lab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Long description; the summary line is CPACK_PACKAGE_DESCRIPTION_SUMMARY and CPack indents
# the lines itself. (No double quotes: they do not survive CPackConfig.cmake.)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Desktop workbench for the lab Modeling and Identification of the Parrot
AR.Drone, replacing its MATLAB/Simulink files: the quadrotor model and its
linearization, the two height control schemes, an interactive root locus with
the loop delay, the Table 1 step experiments against the real flights, grey-box
identification of the closed-loop height dynamics, and a one-click PDF lab
report. Every computation is also available on the command line.")
# Depends computed by dpkg-shlibdeps from the linked shared libraries (the project's own
# libraries are static, so no RPATH is needed).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Wayland and other platform plugins; the report's PDF is set in DejaVu Sans.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-qpa-plugins, fonts-dejavu-core")
include(CPack)
