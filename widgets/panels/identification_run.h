#pragma once
/// \file One identification of the Identification panel: the request (with the path of each of
/// its flights) in, the outcome out. Plain data; include it with the core headers, before Qt's.
#include "core/ident/identification.h"

#include <QString>

#include <optional>
#include <vector>

namespace ardrone::widgets {

struct IdentificationRun {
    ident::IdentificationRequest request;
    std::vector<QString> paths; ///< one per request flight
    // Written by the worker, read once it finished.
    bool cancelled = false;
    QString error;
    std::optional<ident::IdentificationResult> result;
};

} // namespace ardrone::widgets
