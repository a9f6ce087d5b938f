#pragma once
/// \file The computations of 3.3 (the identification, the structure search with
/// leave-one-flight-out, the equality test) on worker threads, started as soon as the flights are
/// read so they run while the figures of 2.1-3.2 are drawn on the GUI thread (Qt draws widgets
/// there only). The part of 3.3 waits for them, polling the report's progress (the window
/// repaints, Cancel is seen); a cancelled or failed report stops them and waits for them before
/// anything they read goes away. The search comes from its cache when it has been done on the
/// same flights before (app/report/report_search_cache.h).
#include "core/ident/identification.h"
#include "core/ident/parameter_equality.h"
#include "core/ident/structure_search.h"

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ardrone::report {

class Progress;

class IdentificationJobs {
public:
    /// Starts the jobs on `flights` with the structure `structure` (parseStructure's
    /// text): the identification always, the search with >= 2 flights, the equality test for a
    /// grey-box structure with >= 2 flights.
    IdentificationJobs(std::vector<ident::FlightData> flights, const std::string& structure,
                       double mass);
    /// Asks the jobs to stop and waits for them.
    ~IdentificationJobs();
    IdentificationJobs(const IdentificationJobs&) = delete;
    IdentificationJobs& operator=(const IdentificationJobs&) = delete;

    const ident::IdentificationRequest& request() const { return m_request; }
    /// Each waits for its job (polling `progress`), then returns its result or throws its error.
    const ident::IdentificationResult& identification(const Progress& progress);
    /// Empty when not run (fewer than two flights).
    const std::optional<ident::StructureSearchResult>& search(const Progress& progress);
    /// Empty when not run (a transfer-function structure or fewer than two flights).
    const std::optional<ident::EqualityResult>& equality(const Progress& progress);
    /// The search came from the cache of an identical earlier run (valid after search()).
    bool searchFromCache() const { return m_searchCached; }

private:
    template <typename T> T take(std::future<T>& job, const Progress& progress);
    ident::IdentificationRequest m_request;
    std::atomic<bool> m_cancelled{false};
    bool m_searchCached = false; ///< written by the search's job, read after it finished
    std::future<ident::IdentificationResult> m_identificationJob;
    std::future<ident::StructureSearchResult> m_searchJob;
    std::future<ident::EqualityResult> m_equalityJob;
    std::optional<ident::IdentificationResult> m_identification;
    std::optional<ident::StructureSearchResult> m_search;
    std::optional<ident::EqualityResult> m_equality;
};

} // namespace ardrone::report
