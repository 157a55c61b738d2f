#include "row_tasks.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "rubicon/text/expression.hpp"

namespace rubicon::interchange::detail {

namespace {

void setOrigin(ImportedRow& item, RowPart part, const SourceLocation& where, bool verbatim = false) {
    item.origins[static_cast<std::size_t>(part)] = where;
    item.verbatim[static_cast<std::size_t>(part)] = verbatim;
}

// A robot of the base plan named in `column`, or the base plan's only robot where the cell is empty.
std::string robotOf(const RowReader& row, std::string_view column, const RowContext& context, const std::string& fallback) {
    std::vector<std::string> robots;
    for (const RobotBase& r : context.robots) robots.push_back(r.id);
    if (auto robot = row.text(column)) {
        if (std::find(robots.begin(), robots.end(), *robot) == robots.end())
            row.error(column, fmt::format("the base plan has no robot '{}'; {}", *robot, text::suggestion(*robot, robots)));
        return *robot;
    }
    if (!fallback.empty()) return fallback;
    if (robots.size() == 1) return robots.front();
    row.error(column,
              context.robots.empty() ? std::string("the base plan has no robot to place the component")
                                     : fmt::format("the base plan has {} robots; name one in a 'robot' column", context.robots.size()));
    return {};
}

std::optional<std::string> crewOf(const RowReader& row, std::string_view column, const RowContext& context) {
    auto crew = row.text(column);
    if (crew && std::find(context.crews.begin(), context.crews.end(), *crew) == context.crews.end())
        row.error(column, fmt::format("the base plan has no crew '{}'; {}", *crew, text::suggestion(*crew, context.crews)));
    return crew;
}

std::optional<std::string> idOf(const RowReader& row, std::string_view column) {
    auto id = row.text(column);
    if (id && !isPlanId(*id)) row.error(column, fmt::format("'{}' is not an id: use letters, digits, '-', '_' and '.'", *id));
    return id;
}

std::optional<double> durationOf(const RowReader& row, std::string_view column, double least) {
    const std::optional<double> value = row.number(column);
    if (!value) return std::nullopt;
    if (*value < least || *value > kMaxDuration) {
        row.error(column, least > 0.0 ? "crew work takes more than 0 and at most 365 days" : "a crew step takes from 0 to 365 days");
        return std::nullopt;
    }
    return value;
}

// Cells that only mean something beside another (`stage_robot` without a `stage`) are errors, not
// silently dropped.
void refuseWithout(const RowReader& row, std::string_view owner, std::initializer_list<std::string_view> columns) {
    if (row.text(owner)) return;
    for (const std::string_view column : columns)
        if (row.text(column)) row.error(column, fmt::format("given, but the row has no '{}' it belongs to", owner));
}

void readStage(const RowReader& row, const RowContext& context, const std::optional<PlacedAt>& placed, ImportedRow& item) {
    refuseWithout(row, "stage", {"stage_task", "stage_robot", "stage_hold"});
    const std::optional<CellPose> place = poseOfCell(row, "stage", item, placed, context);
    if (!place) return;
    StagedPick stage;
    stage.place = place->pose;
    setOrigin(item, RowPart::stage, row.textStart("stage"), place->verbatim);
    stage.task = idOf(row, "stage_task").value_or(item.task + "-stage");
    setOrigin(item, RowPart::stageTask, row.where(row.text("stage_task") ? "stage_task" : "stage"));
    stage.robot = robotOf(row, "stage_robot", context, item.robot);
    if (auto hold = row.text("stage_hold")) {
        stage.hold = *hold;
        setOrigin(item, RowPart::stageHold, row.textStart("stage_hold"), true);
    }
    item.stage = std::move(stage);
}

void readWork(const RowReader& row, const RowContext& context, ImportedRow& item) {
    refuseWithout(row, "work", {"work_crew", "work_duration"});
    const std::optional<std::string> work = idOf(row, "work");
    if (!work) return;
    setOrigin(item, RowPart::work, row.where("work"));
    CrewWork crewWork;
    crewWork.task = item.task + "-" + *work;
    if (auto crew = crewOf(row, "work_crew", context)) crewWork.crew = *crew;
    else if (item.crew) crewWork.crew = *item.crew;
    else row.error("work", "crew work needs a crew: name one in 'work_crew' (or the row's 'crew')");
    if (auto duration = durationOf(row, "work_duration", 1e-3)) crewWork.duration = *duration;
    else if (!row.text("work_duration"))
        row.error(row.cell("work_duration") ? "work_duration" : "work", "crew work needs its duration in 'work_duration'");
    item.work = std::move(crewWork);
}

}  // namespace

void readRowTasks(const RowReader& row, const RowContext& context, const std::optional<PlacedAt>& placed, ImportedRow& item) {
    item.task = idOf(row, "task").value_or("T-" + item.id);
    setOrigin(item, RowPart::task, row.where("task"));
    item.robot = robotOf(row, "robot", context, {});
    item.crew = crewOf(row, "crew", context);
    if (!item.crew && context.crews.size() == 1) item.crew = context.crews.front();
    for (auto [column, field] : {std::pair{"connect", &item.connect}, std::pair{"align", &item.align}, std::pair{"disconnect", &item.disconnect}})
        if (auto value = durationOf(row, column, 0.0)) *field = *value;
    if (auto hold = row.text("task_hold")) {
        item.taskHold = *hold;
        setOrigin(item, RowPart::taskHold, row.textStart("task_hold"), true);
    }
    readStage(row, context, placed, item);
    readWork(row, context, item);
    setOrigin(item, RowPart::after, row.where("after"));
}

}  // namespace rubicon::interchange::detail
