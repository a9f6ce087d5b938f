#pragma once
/// \file One identification of the Identification panel: the request (with the path of each of
/// its flights) in, the outcome out. Plain data; include it with the core headers, before Qt's.
#include "core/ident/identification.h"
#include "core/ident/structure_search.h"

#include <QString>

#include <optional>
#include <vector>

namespace ardrone::widgets {

struct IdentificationRun {
    ident::IdentificationRequest request;
    std::vector<QString> paths; ///< one per request flight
    /// Search every default structure (leave-one-flight-out) instead of fitting request's.
    bool searchStructures = false;
    // Written by the worker, read once it finished.
    bool cancelled = false;
    QString error;
    std::optional<ident::IdentificationResult> result;
    std::optional<ident::StructureSearchResult> search;
};

} // namespace ardrone::widgets
