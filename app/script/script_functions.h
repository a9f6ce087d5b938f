#pragma once
/// \file The function files written beside ardrone_lab.m (Octave runs no functions defined in a
/// script before their use, MATLAB wants them at its end: files work in both).
#include <string>
#include <vector>

namespace ardrone::script {

struct FunctionFile {
    std::string name; ///< "ardrone_lab_check.m"
    std::string text;
};

/// ardrone_lab_check.m, ardrone_lab_has.m, ardrone_lab_tf_coefficients.m, ardrone_lab_pade.m,
/// ardrone_lab_step_characteristics.m, ardrone_lab_kit_loop.m, ardrone_lab_breakaways.m and
/// ardrone_lab_crossing.m.
const std::vector<FunctionFile>& functionFiles();

} // namespace ardrone::script
