# Precompiled headers: the heavy third-party headers (Eigen/Dense, nlohmann/json, QtWidgets,
# qcustomplot.h) are parsed once per target family instead of once per source file.
# -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without them (checks that every file includes
# what it uses).
set(ARDRONE_PCH_CORE <vector> <string> <complex> <cmath> <algorithm> <functional> <memory>
                     <Eigen/Dense> <nlohmann/json.hpp>)
set(ARDRONE_PCH_QT ${ARDRONE_PCH_CORE} <QtWidgets> <qcustomplot.h>)
