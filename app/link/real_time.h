#pragma once
/// \file Real-time scheduling for the threads with deadlines: the flight engine and the emulated
/// drone (a stand-in for the drone's own hardware, which a loaded desktop must not slow down).
#include <QString>

namespace ardrone::link {

/// SCHED_FIFO priorities [1..99]: above every normal thread, below the kernel's own real-time
/// threads (50); the engine above the emulated drone it commands.
constexpr int kEngineRealTimePriority = 20;
constexpr int kEmulatorRealTimePriority = 19;

/// Asks for SCHED_FIFO at `priority` for the calling thread; empty on success, else the reason
/// (no CAP_SYS_NICE, no rtprio limit): the thread then runs at normal priority.
QString requestRealTimeScheduling(int priority);

} // namespace ardrone::link
