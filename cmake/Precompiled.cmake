# Precompiled headers for the heavy third-party headers, one per target family (the libraries
# of a family and the tests reuse it). -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without.
# Measured (GCC 12, -O3, user+sys per source): core/lti/pade.cpp 1.6 s without, 1.35 s with
# <Eigen/Dense>, 3.1 s with Eigen + nlohmann/json + std (loading a big PCH costs more than it
# saves); widgets/panels/height_control/height_control_panel.cpp 10.1 s without, 9.1 s with Eigen +
# qcustomplot.h (385 MB: it pulls in QtWidgets). nlohmann/json stays out: the headers declare it
# through <nlohmann/json_fwd.hpp> and only the few sources that build JSON parse json.hpp.
set(ARDRONE_PCH_CORE <Eigen/Dense>)
set(ARDRONE_PCH_QT <Eigen/Dense> <qcustomplot.h> <QtWidgets>)
