#pragma once
// rubicon view RUN and rubicon report RUN (docs/viewer.md).
#include <filesystem>

namespace rubicon::cli {

struct ViewCommandOptions {
    std::filesystem::path run;     // the folder `rubicon simulate` wrote
    std::filesystem::path folder;  // -o: where the viewer goes (default RUN/viewer)
    bool quiet = false;
    bool force = false;
};

// Writes the interactive viewer (index.html, viewer.js, viewer.css, data.js) and prints the page
// to open.
int runView(const ViewCommandOptions& options);

struct ReportCommandOptions {
    std::filesystem::path run;
    std::filesystem::path file;  // -o: the HTML file (default RUN/report.html)
    bool quiet = false;
    bool force = false;
};

// Writes the self-contained HTML report.
int runReport(const ReportCommandOptions& options);

}  // namespace rubicon::cli
