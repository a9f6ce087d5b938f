#pragma once
/// \file Closed-loop step response with the loop delay EXACT (no Pade):
///
///   y = L(s) e^(-s tau) e,  e = r - y,  r = 1 for t >= 0,
///
/// the delay-differential equation that MATLAB solves for feedback(L * exp(-tau s), 1). Its
/// closed loop is not rational, so it is simulated: with the step h adjusted so that tau = M h
/// exactly, the error e(t) = r - w(t - tau) (w the output of the rational part) is known one
/// delay ahead and the rational part runs explicitly, e linear between samples (first-order
/// hold, one matrix exponential). Every kink of e sits on a sample, so the error is O(h^2).
#include "core/lti/time_response.h"
#include "core/lti/transfer_function.h"

namespace ardrone::lti {

/// The step of the unity-feedback loop around `openLoop` = L(s) e^(-s tau) (tau from
/// openLoop.delay, > 0), samples t = 0, h, ..., <= duration with h = tau / ceil(tau / dt) <= dt.
/// InputError for a discrete or improper open loop, tau <= 0, dt or duration not > 0, or more
/// than 1e7 samples.
TimeResponse closedLoopStepWithDelay(const TransferFunction& openLoop, double duration, double dt);

} // namespace ardrone::lti
