#include "app/report/report_output.h"

#include "core/common/error.h"
#include "core/io/output_file.h"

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
/// The previous report's index, parked in the staging folder during a commit.
constexpr const char* kPreviousIndexName = "previous-report.json";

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

void renameOrThrow(const fs::path& from, const fs::path& to)
{
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec)
        throw InputError("cannot write '" + to.string() + "': " + ec.message());
}

} // namespace

void checkReportTargets(const std::string& outDir)
{
    const fs::path out(outDir);
    checkRegularOrAbsent(out / kIndexName);
    checkRegularOrAbsent(out / "report.pdf");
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

    std::error_code ec;
    const fs::path parked = staging / kPreviousIndexName;
    if (!fs::exists(parked, ec) && fs::is_regular_file(out / kIndexName, ec))
        renameOrThrow(out / kIndexName, parked);
    const std::set<std::string> kept(files.begin(), files.end());
    for (const std::string& old : indexedFiles(parked))
        if (!kept.count(old))
            fs::remove(out / old, ec);
    for (const std::string& file : files) {
        if (file == kIndexName || !fs::exists(staging / file, ec))
            continue; // the index goes last; a missing file was moved by a killed commit
        fs::create_directories((out / file).parent_path(), ec);
        renameOrThrow(staging / file, out / file);
    }
    renameOrThrow(staging / kIndexName, out / kIndexName);
    fs::remove_all(staging, ec);
}

} // namespace ardrone::report
