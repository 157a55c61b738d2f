#pragma once
// rubicon audit RUN: the independent audit of a simulated run as its replay shows it
// (docs/audit.md): every penetration deeper than the tolerance, with task, time and bodies.
#include <filesystem>

namespace rubicon::cli {

struct AuditOptions {
    std::filesystem::path run;  // the folder `rubicon simulate` wrote
    double toleranceMm = 5.0;   // penetrations deeper than this are findings
    double resolutionMm = 2.5;  // no point moves farther than this between two samples
    bool json = false;
    bool quiet = false;
};

// Prints every finding and a summary (or, with json, one JSON object); writes nothing. Exits 1
// with findings, 0 without; a folder that is not a whole run is an InputError (exit 2).
int runAudit(const AuditOptions& options);

}  // namespace rubicon::cli
