#include "app/link/real_time.h"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace ardrone::link {

QString requestRealTimeScheduling(int priority)
{
    sched_param parameters{};
    parameters.sched_priority = priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &parameters);
    if (error == 0)
        return {};
    return QString::fromLocal8Bit(std::strerror(error));
}

} // namespace ardrone::link
