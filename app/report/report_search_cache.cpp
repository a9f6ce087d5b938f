#include "app/report/report_search_cache.h"

#include "core/io/output_file.h"

#include <QByteArray>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::report {

namespace {

using nlohmann::json;

/// Changes whenever the file's layout changes.
constexpr const char* kCacheFormat = "ardrone-lab structure search cache 1";

QString cacheFolder()
{
    const QByteArray overridden = qgetenv("ARDRONE_CACHE_DIR");
    if (!overridden.isEmpty())
        return QString::fromLocal8Bit(overridden);
    return QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation) +
           QStringLiteral("/ardrone-lab");
}

QString cacheFile(const std::string& key)
{
    return cacheFolder() + QStringLiteral("/structure-search-") + QString::fromStdString(key) +
           QStringLiteral(".json");
}

void addNumber(QCryptographicHash& hash, double value)
{
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(&value), sizeof value));
}

void addText(QCryptographicHash& hash, const std::string& text)
{
    addNumber(hash, double(text.size()));
    hash.addData(QByteArrayView(text.data(), qsizetype(text.size())));
}

void addNumbers(QCryptographicHash& hash, const std::vector<double>& values)
{
    addNumber(hash, double(values.size()));
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(values.data()),
                                qsizetype(values.size() * sizeof(double))));
}

void addFlight(QCryptographicHash& hash, const ident::FlightData& flight)
{
    addText(hash, flight.name);
    addNumber(hash, flight.kp);
    addNumber(hash, double(flight.steps.size()));
    for (const sim::HoverStep& step : flight.steps) {
        addNumber(hash, step.time);
        addNumber(hash, step.amplitude);
    }
    addNumber(hash, flight.sampleTime);
    addNumber(hash, flight.windowStart);
    addNumbers(hash, flight.time);
    addNumbers(hash, flight.height);
    addNumbers(hash, flight.reference);
}

/// The program that computes the search: a rebuilt program may compute another result.
std::string programIdentity()
{
    const QFileInfo program(QStringLiteral("/proc/self/exe"));
    const QFileInfo target(program.symLinkTarget());
    return target.absoluteFilePath().toStdString() + " " + std::to_string(target.size()) + " " +
           std::to_string(target.lastModified().toMSecsSinceEpoch());
}

json number(double value)
{
    return std::isfinite(value) ? json(value) : json(nullptr);
}

double numberOf(const json& value)
{
    return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

json numbers(const std::vector<double>& values)
{
    json list = json::array();
    for (double value : values)
        list.push_back(number(value));
    return list;
}

std::vector<double> numbersOf(const json& list)
{
    std::vector<double> values;
    for (const json& value : list)
        values.push_back(numberOf(value));
    return values;
}

json optionalNumber(const std::optional<double>& value)
{
    return value ? json{{"value", number(*value)}} : json::object();
}

std::optional<double> optionalNumberOf(const json& value)
{
    if (!value.contains("value"))
        return std::nullopt;
    return numberOf(value.at("value"));
}

json candidateJson(const ident::SearchCandidate& c)
{
    json warnings = json::array();
    for (const ident::FitWarning& w : c.warnings)
        warnings.push_back({{"code", w.code}, {"message", w.message}, {"severity", w.severity}});
    return {{"name", c.name},
            {"description", c.description},
            {"free_parameters", c.freeParameters},
            {"estimation_fit", number(c.estimationFitPercent)},
            {"held_out_step_fits", numbers(c.heldOutStepFits)},
            {"held_out_step_fit", optionalNumber(c.heldOutStepFit)},
            {"cross_validation_fits", numbers(c.crossValidationFits)},
            {"cross_validation_fit", optionalNumber(c.crossValidationFit)},
            {"aicc", number(c.aicc)},
            {"warnings", warnings},
            {"failure", c.failure},
            {"validation_fit", optionalNumber(c.validationFit)}};
}

ident::SearchCandidate candidateOf(const json& j)
{
    ident::SearchCandidate c;
    c.name = j.at("name").get<std::string>();
    c.structure = ident::parseStructure(c.name);
    c.description = j.at("description").get<std::string>();
    c.freeParameters = j.at("free_parameters").get<int>();
    c.estimationFitPercent = numberOf(j.at("estimation_fit"));
    c.heldOutStepFits = numbersOf(j.at("held_out_step_fits"));
    c.heldOutStepFit = optionalNumberOf(j.at("held_out_step_fit"));
    c.crossValidationFits = numbersOf(j.at("cross_validation_fits"));
    c.crossValidationFit = optionalNumberOf(j.at("cross_validation_fit"));
    c.aicc = numberOf(j.at("aicc"));
    for (const json& w : j.at("warnings"))
        c.warnings.push_back({w.at("code").get<std::string>(), w.at("message").get<std::string>(),
                              w.at("severity").get<std::string>()});
    c.failure = j.at("failure").get<std::string>();
    c.validationFit = optionalNumberOf(j.at("validation_fit"));
    return c;
}

/// Keeps the newest kMaxCachedSearches files.
void pruneCache(const QDir& folder)
{
    const QFileInfoList files =
        folder.entryInfoList({QStringLiteral("structure-search-*.json")}, QDir::Files, QDir::Time);
    for (qsizetype i = kMaxCachedSearches; i < files.size(); ++i)
        QFile::remove(files[i].absoluteFilePath());
}

} // namespace

std::string searchCacheKey(const ident::StructureSearchRequest& request)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    addText(hash, kCacheFormat);
    addText(hash, programIdentity());
    const std::vector<ident::StructureSpec> candidates =
        request.candidates.empty() ? ident::defaultSearchCandidates() : request.candidates;
    addNumber(hash, double(candidates.size()));
    for (const ident::StructureSpec& spec : candidates)
        addText(hash, ident::structureName(spec));
    addNumber(hash, request.crossValidate ? 1.0 : 0.0);
    addNumber(hash, request.mass);
    addNumber(hash, request.maxDelay);
    addNumber(hash, double(request.flights.size()));
    for (const ident::FlightData& flight : request.flights)
        addFlight(hash, flight);
    addNumber(hash, double(request.heldOutSteps.size()));
    for (const ident::FlightData& flight : request.heldOutSteps)
        addFlight(hash, flight);
    return hash.result().toHex().toStdString();
}

std::optional<ident::StructureSearchResult> loadCachedSearch(const std::string& key)
{
    QFile file(cacheFile(key));
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const json document = json::parse(file.readAll().toStdString(), nullptr, false);
    try {
        if (!document.is_object() || document.value("format", "") != kCacheFormat ||
            document.value("key", "") != key)
            return std::nullopt;
        ident::StructureSearchResult result;
        for (const json& candidate : document.at("candidates"))
            result.candidates.push_back(candidateOf(candidate));
        result.validationBasis = document.at("validation_basis").get<std::string>();
        result.proposed = document.at("proposed").get<int>();
        result.proposal = document.at("proposal").get<std::string>();
        return result;
    } catch (const std::exception&) {
        return std::nullopt; // damaged: computed again
    }
}

void storeCachedSearch(const std::string& key, const ident::StructureSearchResult& result)
{
    json candidates = json::array();
    for (const ident::SearchCandidate& c : result.candidates)
        candidates.push_back(candidateJson(c));
    const json document = {
        {"format", kCacheFormat},      {"key", key},
        {"candidates", candidates},    {"validation_basis", result.validationBasis},
        {"proposed", result.proposed}, {"proposal", result.proposal}};
    const QDir folder(cacheFolder());
    if (!QDir().mkpath(folder.absolutePath()))
        return;
    try {
        io::writeFileAtomically(cacheFile(key).toStdString(), document.dump() + "\n");
    } catch (const std::exception&) {
        return; // a cache that cannot be written only costs time
    }
    pruneCache(folder);
}

ident::StructureSearchResult cachedSearch(const ident::StructureSearchRequest& request,
                                          bool& cached)
{
    const std::string key = searchCacheKey(request);
    if (std::optional<ident::StructureSearchResult> kept = loadCachedSearch(key)) {
        cached = true;
        return std::move(*kept);
    }
    cached = false;
    ident::StructureSearchResult result = ident::searchStructures(request);
    storeCachedSearch(key, result);
    return result;
}

} // namespace ardrone::report
