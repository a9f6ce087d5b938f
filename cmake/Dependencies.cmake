# Every dependency is REQUIRED; a missing one stops configuration naming its Debian package.
find_package(PkgConfig)

macro(ardrone_require found debian_package what)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${debian_package}' "
                        "(sudo apt-get install ${debian_package})")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
ardrone_require(Eigen3_FOUND libeigen3-dev "Eigen 3")

find_package(nlohmann_json 3.9 QUIET)
ardrone_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann/json")

ardrone_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
pkg_check_modules(MATIO QUIET IMPORTED_TARGET matio)
ardrone_require(MATIO_FOUND libmatio-dev "matio")

# Qt 6 only: libqcustomplot-dev also installs Qt 5 development files, so ask for Qt6 by name.
find_package(Qt6 QUIET COMPONENTS Core Gui Widgets PrintSupport Network Concurrent Svg Test)
ardrone_require(Qt6_FOUND "qt6-base-dev qt6-svg-dev" "Qt 6")
foreach(component Core Gui Widgets PrintSupport Network Concurrent Svg Test)
  ardrone_require(Qt6${component}_FOUND "qt6-base-dev qt6-svg-dev" "Qt 6 ${component}")
endforeach()

find_package(QCustomPlotQt6 QUIET)
ardrone_require(QCustomPlotQt6_FOUND libqcustomplot-dev "QCustomPlot (Qt 6 build)")

# The report's --cover: the course's cover page put in front of report.pdf (qpdf copies a page of
# another PDF with its fonts and images).
find_package(qpdf QUIET)
ardrone_require(qpdf_FOUND libqpdf-dev "qpdf")
