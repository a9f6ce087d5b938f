#pragma once
/// \file The Root locus panel's readout of one gain: the closed-loop poles with their damping and
/// natural frequency, and the step characteristics, each number written by the one formatter
/// (widgets/common/number_text.h) from core/height/loop_step.h's figures: what
/// `ardrone-lab step` prints for the same loop and gain.
#include "core/height/loop_step.h"

#include <QString>

namespace ardrone::widgets {

/// Lines broken by hand (the label does not wrap): the gain, one line per pole (a conjugate
/// pair once, "a ± bj"), then the step.
QString rootLocusReadout(const height::LoopStep& step);
/// The command whose --json gives the same numbers ("ardrone-lab step --loop kit --kp 2.4").
QString equivalentStepCommand(const height::LoopStep& step);

} // namespace ardrone::widgets
