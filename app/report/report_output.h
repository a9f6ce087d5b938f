#pragma once
/// \file How a report reaches its output folder so that the folder always holds one report,
/// never a mix: one run at a time (a lock), the files composed in a staging folder
/// ".report-staging-<pid>-<hex>" and moved in by a commit whose last step is report.json.
/// The commit first parks the previous report.json in the staging folder, removes the files of
/// the previous report that the new one lacks, moves the new files and then report.json; a run
/// killed anywhere in it is finished by the next run (a staging folder holding report.json is
/// complete), one killed before it is discarded.
#include <string>

namespace ardrone::report {

/// Prefix of the staging folders in the output folder.
constexpr const char* kStagingPrefix = ".report-staging-";

/// Refuses (InputError naming it) a report file or folder in `outDir` that is in the way:
/// report.json or report.pdf not a regular file, figures/ or tables/ not a folder.
void checkReportTargets(const std::string& outDir);

/// With the folder's lock held: finishes (complete) or removes (incomplete) the staging folders
/// left by killed runs. Returns how many it found.
int recoverStagings(const std::string& outDir);

/// Moves the complete report staged in `staging` (its report.json lists the files) into
/// `outDir` as described above; the staging folder is removed.
void commitStaging(const std::string& staging, const std::string& outDir);

} // namespace ardrone::report
