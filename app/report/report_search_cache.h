#pragma once
/// \file The structure search of 3.3 kept on disk by the content of what it was computed from:
/// the flights' samples, gains, steps and windows, the candidates, the mass, the delay bound and
/// the program itself (its executable's size and time), so a report of the same flights, written
/// again after a change of gains, authors or cover, takes the search from the cache instead of
/// refitting 29 structures. A missing, damaged or foreign cache file is recomputed; a cache that
/// cannot be written is not an error.
///
/// Folder: $ARDRONE_CACHE_DIR, else the user's cache folder + "/ardrone-lab"
/// (~/.cache/ardrone-lab); files "structure-search-<sha256>.json", the oldest beyond
/// kMaxCachedSearches removed.
#include "core/ident/structure_search.h"

#include <optional>
#include <string>

namespace ardrone::report {

constexpr int kMaxCachedSearches = 16;

/// SHA-256 (hex) of everything the search's result depends on.
std::string searchCacheKey(const ident::StructureSearchRequest& request);

/// The cached result for `key`, if there is a readable one.
std::optional<ident::StructureSearchResult> loadCachedSearch(const std::string& key);

/// Keeps `result` under `key` (silently nothing when the folder cannot be written).
void storeCachedSearch(const std::string& key, const ident::StructureSearchResult& result);

/// The search of `request`, from the cache or computed (and then kept); `cached` tells which.
ident::StructureSearchResult cachedSearch(const ident::StructureSearchRequest& request,
                                          bool& cached);

} // namespace ardrone::report
