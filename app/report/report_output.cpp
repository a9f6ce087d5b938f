#include "app/report/report_output.h"

#include "core/common/error.h"
#include "core/io/output_file.h"

#include <QCryptographicHash>
#include <QFile>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>
#include <vector>

namespace ardrone::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kIndexName = "report.json";
/// The previous report's files, parked in the staging folder during a commit.
constexpr const char* kPreviousFolder = "previous";

/// The relative paths an index lists; only plain paths inside the folder (no "..", not
/// absolute), so a damaged index cannot name files elsewhere.
std::vector<std::string> indexedFiles(const fs::path& index)
{
    std::ifstream in(index, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
    std::vector<std::string> files;
    if (!document.is_object() || !document.contains("files") || !document["files"].is_array())
        return files;
    for (const nlohmann::json& entry : document["files"]) {
        if (!entry.is_object() || !entry.contains("path") || !entry["path"].is_string())
            continue;
        const fs::path path = fs::path(entry["path"].get<std::string>()).lexically_normal();
        if (path.empty() || path.is_absolute() || *path.begin() == "..")
            continue;
        files.push_back(path.generic_string());
    }
    return files;
}

void refuse(const fs::path& path, const std::string& what)
{
    throw InputError("--out: '" + path.string() + "' is in the way of the report (" + what +
                     "); it is not replaced");
}

void checkRegularOrAbsent(const fs::path& path)
{
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (!ec && fs::exists(status) && !fs::is_regular_file(status))
        refuse(path, "not a regular file");
}

void checkFolderOrAbsent(const fs::path& path)
{
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!ec && fs::exists(status) && !fs::is_directory(status))
        refuse(path, "not a folder");
}

} // namespace

std::string fileSha256(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!file.open(QIODevice::ReadOnly) || !hash.addData(&file))
        return {};
    return hash.result().toHex().toStdString();
}

void checkReportTargets(const std::string& outDir)
{
    const fs::path out(outDir);
    checkRegularOrAbsent(out / kIndexName);
    checkRegularOrAbsent(out / "report.pdf");
    checkRegularOrAbsent(out / "report.tex");
    std::error_code ec;
    if (fs::is_regular_file(out / "report.tex", ec)) {
        std::ifstream in(out / kIndexName, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        const nlohmann::json index = nlohmann::json::parse(text, nullptr, false);
        const std::string written =
            index.is_object() ? index.value(kLatexHashField, std::string()) : std::string();
        if (written != fileSha256((out / "report.tex").string()))
            throw InputError("--out: '" + (out / "report.tex").string() +
                             "' was changed since the report wrote it (your text?): it is not "
                             "replaced; move it away or write the report to another --out");
    }
    checkFolderOrAbsent(out / "figures");
    checkFolderOrAbsent(out / "tables");
}

int recoverStagings(const std::string& outDir)
{
    std::vector<fs::path> stale;
    std::error_code ec;
    const std::string prefix = kStagingPrefix;
    for (fs::directory_iterator it(outDir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().compare(0, prefix.size(), prefix) == 0)
            stale.push_back(it->path());
    for (const fs::path& staging : stale) {
        if (fs::is_regular_file(staging / kIndexName, ec))
            commitStaging(staging.string(), outDir);
        fs::remove_all(staging, ec);
    }
    return int(stale.size());
}

void commitStaging(const std::string& stagingDir, const std::string& outDir)
{
    const fs::path staging(stagingDir), out(outDir);
    const std::vector<std::string> files = indexedFiles(staging / kIndexName);
    checkReportTargets(outDir);
    for (const std::string& file : files)
        checkRegularOrAbsent(out / file);

    // The previous report's files, its index first (a killed commit parked it already), and
    // whatever the new report replaces, move aside into the staging folder before a new file
    // moves in; a failed move puts everything back as it was.
    std::error_code ec;
    const fs::path parked = staging / kPreviousFolder;
    const fs::path parkedIndex = parked / kIndexName;
    std::vector<std::string> previous = {kIndexName};
    for (const std::string& old :
         indexedFiles(fs::exists(parkedIndex, ec) ? parkedIndex : out / kIndexName))
        if (old != kIndexName)
            previous.push_back(old);
    previous.insert(previous.end(), files.begin(), files.end());
    std::vector<std::pair<fs::path, fs::path>> moved; // (from, to), to undo in reverse
    const auto move = [&](const fs::path& from, const fs::path& to, const fs::path& named) {
        fs::create_directories(to.parent_path(), ec);
        std::error_code failed;
        fs::rename(from, to, failed);
        if (failed)
            throw InputError("cannot replace '" + named.string() + "': " + failed.message() +
                             "; the previous report is kept as it was");
        moved.emplace_back(from, to);
    };
    try {
        const std::set<std::string> incoming(files.begin(), files.end());
        std::set<std::string> done;
        for (const std::string& old : previous) {
            // A new file no longer staged was moved in by a killed commit: it stays.
            const bool movedIn = incoming.count(old) && !fs::exists(staging / old, ec);
            if (done.insert(old).second && !movedIn &&
                fs::exists(fs::symlink_status(out / old, ec)))
                move(out / old, parked / old, out / old);
        }
        // The index goes last; a file already gone was moved by a killed commit.
        for (const std::string& file : files)
            if (file != kIndexName && fs::exists(staging / file, ec))
                move(staging / file, out / file, out / file);
        move(staging / kIndexName, out / kIndexName, out / kIndexName);
    } catch (const InputError&) {
        for (auto it = moved.rbegin(); it != moved.rend(); ++it)
            fs::rename(it->second, it->first, ec);
        throw;
    }
    fs::remove_all(staging, ec);
}

} // namespace ardrone::report
