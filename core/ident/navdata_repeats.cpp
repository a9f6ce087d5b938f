#include "core/ident/navdata_repeats.h"

#include "core/common/format.h"

#include <algorithm>

namespace ardrone::ident {

namespace {

const char* const kFreezeCode = "navdata-freeze";
const char* const kStaleCode = "stale-navdata";

/// The columns of `record` that come from the drone's navdata (the integrated positions left
/// out), the height column included.
std::vector<Eigen::Index> navdataColumns(const io::FlightRecord& record)
{
    std::vector<Eigen::Index> columns;
    for (Eigen::Index j = 0; j < record.channels.cols(); ++j) {
        const std::string name =
            std::size_t(j) < record.signalNames.size() ? record.signalNames[std::size_t(j)] : "";
        if (name != "x_e" && name != "y_e")
            columns.push_back(j);
    }
    return columns;
}

} // namespace

bool staleSamplesDetectable(const io::FlightRecord& record)
{
    if (record.channels.rows() != Eigen::Index(record.time.size()))
        return false;
    for (Eigen::Index j : navdataColumns(record))
        if (j != record.heightColumn)
            return true;
    return false;
}

std::vector<bool> staleSamples(const io::FlightRecord& record)
{
    std::vector<bool> stale(record.time.size(), false);
    if (!staleSamplesDetectable(record))
        return stale;
    const std::vector<Eigen::Index> columns = navdataColumns(record);
    for (std::size_t k = 1; k < stale.size(); ++k) {
        bool same = record.height[k] == record.height[k - 1];
        for (std::size_t c = 0; same && c < columns.size(); ++c)
            same = record.channels(Eigen::Index(k), columns[c]) ==
                   record.channels(Eigen::Index(k - 1), columns[c]);
        stale[k] = same;
    }
    return stale;
}

NavdataRepeats navdataRepeats(const std::vector<bool>& stale, const std::vector<double>& time,
                              bool detectable)
{
    NavdataRepeats r;
    r.detectable = detectable;
    r.samples = int(stale.size());
    int run = 0;
    for (std::size_t k = 0; k <= stale.size(); ++k) {
        if (k < stale.size() && stale[k]) {
            ++r.repeats;
            ++run;
            continue;
        }
        if (run >= kFreezeSamples) {
            ++r.freezes;
            r.frozen += run;
        }
        if (run > r.longestRun) {
            r.longestRun = run;
            r.longestStart = time[k - std::size_t(run)];
            const double interval = time.size() > 1 ? time[1] - time[0] : 0.0;
            r.longestDuration = run * interval;
        }
        run = 0;
    }
    return r;
}

std::vector<FitWarning> navdataWarnings(const NavdataRepeats& r, bool modelsHeldMeasurement)
{
    std::vector<FitWarning> warnings;
    const std::string handled =
        modelsHeldMeasurement
            ? "the fit simulates the controller's held measurement and leaves the repeated "
              "samples out of its cost"
            : "a transfer-function fit takes them as measurements; a grey-box structure "
              "simulates the controller's held measurement";
    if (r.longestDuration >= kFreezeWarningSeconds)
        warnings.push_back(
            {kFreezeCode, "the navdata froze for " + formatNumber(r.longestDuration, 3) + " s (" +
                              std::to_string(r.longestRun) + " samples repeated from " +
                              formatNumber(r.longestStart, 4) +
                              " s): the controller saw a constant height meanwhile; " + handled +
                              "; check the result with a window that leaves the freeze out"});
    const double fraction = r.samples > 0 ? double(r.repeats) / r.samples : 0.0;
    if (fraction > kStaleWarningFraction)
        warnings.push_back(
            {kStaleCode, std::to_string(r.repeats) + " of " + std::to_string(r.samples) +
                             " samples (" + formatNumber(100.0 * fraction, 3) +
                             " %) repeat the previous navdata exactly (stale: no new packet "
                             "reached the controller); " +
                             handled});
    return warnings;
}

bool isNavdataWarning(const FitWarning& warning)
{
    return warning.code == kFreezeCode || warning.code == kStaleCode;
}

} // namespace ardrone::ident
