#pragma once
/// \file The settings `report` and `script` share: --data, --out, --params, --kp, --kd, --pade
/// and --structure, as options and read into a report::ReportRequest.
#include "app/cli/cli_args.h"
#include "app/report/report_builder.h"

#include <string>
#include <vector>

namespace ardrone::cli {

/// The seven options and then `more`; `outHelp` says what --out receives, `structureHelp` what
/// --structure does.
std::vector<OptionSpec> reportSettingOptions(const std::string& outHelp,
                                             const std::string& structureHelp,
                                             const std::vector<OptionSpec>& more = {});

/// The request of those options; InputError when --data or --out is missing (`outWhat` names
/// what --out receives) or --data is empty.
report::ReportRequest reportRequestFromArgs(const CliArgs& args, const std::string& outWhat);

/// The options given in `args` over `request` (those not given keep request's values; --params
/// replaces request.parameters).
void applyReportSettings(const CliArgs& args, report::ReportRequest& request);

} // namespace ardrone::cli
