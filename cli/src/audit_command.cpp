#include "audit_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "console.hpp"
#include "exit_codes.hpp"
#include "progress_bar.hpp"
#include "render_command.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/replay_audit.hpp"

namespace rubicon::cli {

namespace {

// 1234567 -> "1,234,567"
std::string grouped(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

// Seconds as h:mm:ss.
std::string clock(double seconds) {
    const auto s = static_cast<long long>(std::floor(std::max(0.0, seconds)));
    return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

double millimetres(double metres) { return metres * 1000.0; }

void checkSetting(const char* name, double mm, bool zeroAllowed) {
    if (!std::isfinite(mm) || mm < 0.0 || (!zeroAllowed && mm == 0.0) || mm > 1000.0)
        throw ArgumentError(fmt::format("{} {} mm: give millimetres, {} 1000", name, mm, zeroAllowed ? "from 0 to" : "more than 0, up to"));
}

}  // namespace

int runAudit(const AuditOptions& options) {
    checkSetting("--tolerance", options.toleranceMm, true);
    checkSetting("--resolution", options.resolutionMm, false);
    engine::AuditSettings settings;
    settings.tolerance = options.toleranceMm / 1000.0;
    settings.resolution = options.resolutionMm / 1000.0;

    scenes::RunAudit audit;
    {
        ProgressBar bar("h of process time audited", !options.quiet && !options.json);
        audit = scenes::auditRun(options.run, settings, [&](double done, double total) {
            // Whole hours, and the last at the end: the bar is full (and its log line says done) when the audit is.
            const auto hours = static_cast<std::size_t>(std::ceil(total / 3600.0));
            bar.update(done >= total ? hours : std::min(hours, static_cast<std::size_t>(done / 3600.0)), hours);
        });
    }
    const engine::PoseAuditReport& r = audit.report;
    if (options.json) {
        nlohmann::ordered_json j;
        j["format"] = "rubicon audit 1";
        j["run"] = options.run.string();
        j["plan"] = audit.plan;
        j["settings"] = {{"tolerance_mm", options.toleranceMm}, {"resolution_mm", options.resolutionMm}};
        nlohmann::ordered_json findings = nlohmann::ordered_json::array();
        for (const engine::PoseAuditFinding& f : r.findings)
            findings.push_back({{"task", f.task.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(f.task)},
                                {"time_s", std::round(f.time * 1000.0) / 1000.0},
                                {"time", clock(f.time)},
                                {"body", f.body},
                                {"other", f.other},
                                {"depth_mm", std::round(millimetres(f.depth) * 100.0) / 100.0}});
        j["findings"] = std::move(findings);
        j["counts"] = {{"findings", r.findings.size()}, {"frames", audit.frames},    {"bodies", audit.bodies},      {"intervals", r.intervals},
                       {"samples", r.samples},          {"pair_tests", r.pairTests}, {"coarse_intervals", r.coarse}};
        j["deepest_mm"] = std::round(millimetres(r.deepest) * 100.0) / 100.0;
        j["clean"] = r.clean();
        // Replace invalid UTF-8 in names rather than fail: the JSON stays JSON.
        out(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
        return r.clean() ? kExitOk : kExitRejected;
    }
    if (!options.quiet)
        say("audit of {} (plan '{}'): {} frames, {} bodies, {:.2f} h of process time\n", printable(options.run.string()), printable(audit.plan),
            grouped(audit.frames), grouped(audit.bodies), audit.duration / 3600.0);
    for (const engine::PoseAuditFinding& f : r.findings)
        say("{}: {:.3f} s ({}): '{}' into '{}' by {:.1f} mm\n", f.task.empty() ? std::string("-") : printable(f.task), f.time, clock(f.time),
            printable(f.body), printable(f.other), millimetres(f.depth));
    if (r.clean()) say("no penetration deeper than {:g} mm", options.toleranceMm);
    else say("{} penetration{} deeper than {:g} mm", grouped(r.findings.size()), r.findings.size() == 1 ? "" : "s", options.toleranceMm);
    say(" (resolution {:g} mm): {} samples, {} pair tests, deepest overlap seen {:.2f} mm\n", options.resolutionMm, grouped(r.samples),
        grouped(r.pairTests), millimetres(r.deepest));
    if (r.coarse > 0)
        say("note: {} interval{} moved a body so far that {} samples could not keep to the resolution there\n", grouped(r.coarse),
            r.coarse == 1 ? "" : "s", grouped(engine::kMaxSamplesPerInterval));
    return r.clean() ? kExitOk : kExitRejected;
}

}  // namespace rubicon::cli
