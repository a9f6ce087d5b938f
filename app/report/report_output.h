#pragma once
/// \file How a report reaches its output folder so that the folder always holds one report,
/// never a mix: one run at a time (a lock), the files composed in a staging folder
/// ".report-staging-<pid>-<hex>" and moved in by a commit whose last step is report.json.
/// The commit first parks the previous report (report.json first, then its files and whatever
/// else the new one replaces) in the staging folder, then moves the new files and last
/// report.json; a move that fails puts every file back where it was (the previous report stays
/// whole). A run killed anywhere in it is finished by the next run (a staging folder holding
/// report.json is complete), one killed before it is discarded.
#include <string>

namespace ardrone::report {

/// Prefix of the staging folders in the output folder.
constexpr const char* kStagingPrefix = ".report-staging-";

/// Refuses (InputError naming it) a report file or folder in `outDir` that is in the way:
/// report.json, report.pdf or report.tex not a regular file, figures/ or tables/ not a folder,
/// or a report.tex that was edited since the report wrote it (its SHA-256 differs from the one
/// report.json recorded): the students' text is never written over.
void checkReportTargets(const std::string& outDir);

/// SHA-256 (hex) of a file's bytes; empty when it cannot be read.
std::string fileSha256(const std::string& path);

/// Field of report.json holding report.tex's SHA-256.
constexpr const char* kLatexHashField = "tex_sha256";

/// With the folder's lock held: finishes (complete) or removes (incomplete) the staging folders
/// left by killed runs. Returns how many it found.
int recoverStagings(const std::string& outDir);

/// Moves the complete report staged in `staging` (its report.json lists the files) into
/// `outDir` as described above; the staging folder is removed.
void commitStaging(const std::string& staging, const std::string& outDir);

} // namespace ardrone::report
