#pragma once
/// \file The report's parts, one per block of the handout (2.1-2.9 model, 2.10-2.11 height
/// control, 3.1-3.2 experiments, 3.3 identification), each behind ReportPart and writing
/// through the shared ReportContext. Their fixed text is in resources/report/<part>.md.
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/height/kit_loop.h"
#include "core/model/parameters.h"

#include "app/report/report_builder.h"
#include "app/report/report_evidence.h"
#include "app/report/report_identification_jobs.h"
#include "app/report/report_writer.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ardrone::report {

/// Flight of one Table 1 row, if present and readable.
struct RowFlight {
    experiment::Table1Row row;
    std::string path;     ///< as read (the --data folder as given)
    std::string shown;    ///< as the report names it: "flight-data/height_step_0_5_1_0.mat"
    bool present = false; ///< the file is there (readable or not)
    std::optional<io::FlightRecord> record;
    std::string problem; ///< why there is no record (no path in it but `shown`)
};

/// What every part reads, and where it writes.
struct ReportContext {
    const ReportOptions& options;
    const model::QuadrotorParameters& parameters;
    double kp;                             ///< k_p of 2.10 [(m/s)/m]
    double kd;                             ///< k_d of 2.10, the default resolved [N s/m]
    const std::vector<RowFlight>& flights; ///< one per Table 1 row, in its order
    const height::KitLoopAnalysis& kit;    ///< the kit loop with its delay (2.11, 3.2)
    const Evidence& evidence;              ///< the commands under the tables
    /// The computations of 3.3, running since the flights were read (none: no identification).
    IdentificationJobs* identification;
    /// Flights without a usable identification window: "file: why".
    const std::vector<std::string>& identificationProblems;
    ReportWriter& out;
    Progress& progress;
};

/// One block of sections of the report.
class ReportPart {
public:
    virtual ~ReportPart() = default;
    /// Writes the sections; steps `context.progress` once per progress step.
    virtual void write(ReportContext& context) const = 0;
};

/// The identification windows of the flights there are (3.3); a flight without one is noted in
/// `problems` ("file: why").
std::vector<ident::FlightData> identificationFlights(const std::vector<RowFlight>& flights,
                                                     std::vector<std::string>& problems);

std::unique_ptr<ReportPart> modelPart();          ///< 2.1-2.9
std::unique_ptr<ReportPart> heightControlPart();  ///< 2.10-2.11
std::unique_ptr<ReportPart> experimentsPart();    ///< 3.1-3.2
std::unique_ptr<ReportPart> identificationPart(); ///< 3.3

} // namespace ardrone::report
