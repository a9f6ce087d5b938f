#include "app/report/report_identification_jobs.h"

#include "app/report/report_search_cache.h"
#include "app/report/report_writer.h"

#include <chrono>

#include <sys/resource.h>

namespace ardrone::report {

namespace {

/// How often a wait for a job lets the window repaint and see Cancel.
constexpr std::chrono::milliseconds kPollInterval(20);
/// The search's threads' nice value (0 the drawing thread's, 19 the lowest).
constexpr int kSearchNiceness = 10;

} // namespace

IdentificationJobs::IdentificationJobs(std::vector<ident::FlightData> flights,
                                       const std::string& structure, double mass)
{
    m_request.flights = std::move(flights);
    m_request.structure = ident::parseStructure(structure);
    m_request.mass = mass;
    m_request.progress = [this](int, int) { return !m_cancelled.load(); };
    const ident::IdentificationRequest& request = m_request;
    const bool several = request.flights.size() >= 2;
    m_identificationJob =
        std::async(std::launch::async, [&request] { return ident::identify(request); });
    if (several) {
        ident::StructureSearchRequest search;
        search.flights = request.flights;
        search.crossValidate = true;
        search.mass = mass;
        search.progress = request.progress;
        m_searchJob = std::async(std::launch::async, [this, search = std::move(search)] {
            // Below the drawing thread (Linux: per thread, inherited by the search's workers):
            // the figures keep a whole core and the search takes what is left.
            setpriority(PRIO_PROCESS, 0, kSearchNiceness);
            return cachedSearch(search, m_searchCached);
        });
    }
    if (several && request.structure.kind != ident::StructureKind::TransferFunction) {
        ident::EqualityRequest equality;
        equality.identification = request;
        m_equalityJob = std::async(std::launch::async, [equality = std::move(equality)] {
            return ident::testParameterEquality(equality);
        });
    }
}

IdentificationJobs::~IdentificationJobs()
{
    m_cancelled = true;
    if (m_identificationJob.valid())
        m_identificationJob.wait();
    if (m_searchJob.valid())
        m_searchJob.wait();
    if (m_equalityJob.valid())
        m_equalityJob.wait();
}

template <typename T> T IdentificationJobs::take(std::future<T>& job, const Progress& progress)
{
    while (job.wait_for(kPollInterval) != std::future_status::ready)
        progress.poll();
    return job.get();
}

const ident::IdentificationResult& IdentificationJobs::identification(const Progress& progress)
{
    if (!m_identification)
        m_identification = take(m_identificationJob, progress);
    return *m_identification;
}

const std::optional<ident::StructureSearchResult>&
IdentificationJobs::search(const Progress& progress)
{
    if (!m_search && m_searchJob.valid())
        m_search = take(m_searchJob, progress);
    return m_search;
}

const std::optional<ident::EqualityResult>& IdentificationJobs::equality(const Progress& progress)
{
    if (!m_equality && m_equalityJob.valid())
        m_equality = take(m_equalityJob, progress);
    return m_equality;
}

} // namespace ardrone::report
