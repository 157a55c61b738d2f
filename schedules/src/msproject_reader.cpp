// Reading MS Project's XML interchange format (MSPDI) with pugixml: tasks, links, resources,
// assignments and custom fields, each problem located at its line and the task's UID.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <pugixml.hpp>
#include <set>

#include "rubicon/io/input_file.hpp"
#include "rubicon/schedules/schedule.hpp"

namespace rubicon::schedules {

namespace fs = std::filesystem;

bool elapsedLagFormat(long long format) { return format % 2 == 0 && ((format >= 4 && format <= 12) || (format >= 36 && format <= 44)); }

const char* describe(LinkType type) {
    switch (type) {
        case LinkType::finish_finish: return "finish-to-finish";
        case LinkType::finish_start: return "finish-to-start";
        case LinkType::start_finish: return "start-to-finish";
        case LinkType::start_start: return "start-to-start";
    }
    return "?";
}

std::string ScheduleTask::label() const { return name.empty() ? fmt::format("task UID {}", uid) : fmt::format("task UID {} '{}'", uid, name); }

std::size_t Schedule::links() const {
    std::size_t n = 0;
    for (const ScheduleTask& t : tasks) n += t.predecessors.size();
    return n;
}

const ScheduleTask* Schedule::task(long long uid) const {
    for (const ScheduleTask& t : tasks)
        if (t.uid == uid) return &t;
    return nullptr;
}

const ScheduleResource* Schedule::resource(long long uid) const {
    for (const ScheduleResource& r : resources)
        if (r.uid == uid) return &r;
    return nullptr;
}

namespace {

// MS Project's field ids of Text1 to Text10, for files that use a field without declaring it.
constexpr long long kText1FieldId = 188743731;

class Reader {
public:
    Reader(const std::string& text, const fs::path& path) : source_(std::make_shared<SourceText>(SourceText{path.string(), text})) {
        lineStarts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') lineStarts_.push_back(i + 1);
    }

    Schedule read() {
        Schedule schedule;
        schedule.file = source_->path;
        pugi::xml_document document;
        const pugi::xml_parse_result parsed = document.load_buffer(source_->text.data(), source_->text.size(), pugi::parse_default);
        if (!parsed) {
            d_.error(locate(static_cast<std::ptrdiff_t>(parsed.offset)),
                     fmt::format("not well-formed XML ({}); is the file complete?", parsed.description()));
            throw InputError(std::move(d_));
        }
        const pugi::xml_node project = document.document_element();
        if (localName(project) != "Project") {
            d_.error(at(project), fmt::format("an MS Project XML file (MSPDI) has <Project> at its root, not <{}>", project.name()));
            throw InputError(std::move(d_));
        }
        schedule.name = text(project, "Name");
        if (schedule.name.empty()) schedule.name = text(project, "Title");
        if (auto start = child(project, "StartDate")) schedule.startDate = start.child_value();
        readFieldNames(project);
        readTasks(project, schedule);
        readResources(project, schedule);
        checkLinks(schedule);
        if (d_.hasErrors()) {
            d_.sortByLocation();
            throw InputError(std::move(d_));
        }
        return schedule;
    }

private:
    static std::string_view localName(const pugi::xml_node& n) {
        std::string_view name = n.name();
        const std::size_t colon = name.find(':');
        return colon == std::string_view::npos ? name : name.substr(colon + 1);
    }
    // A child by its name without a namespace prefix (MSPDI files are written with a default
    // namespace, but some tools prefix it).
    static pugi::xml_node child(const pugi::xml_node& parent, std::string_view name) {
        for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_element && localName(c) == name) return c;
        return {};
    }
    static std::vector<pugi::xml_node> children(const pugi::xml_node& parent, std::string_view name) {
        std::vector<pugi::xml_node> out;
        for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_element && localName(c) == name) out.push_back(c);
        return out;
    }
    static std::string text(const pugi::xml_node& parent, std::string_view name) { return child(parent, name).child_value(); }

    // By the offsets of the lines' starts, found once: a file of thousands of tasks has a place
    // for each, and each must not cost a pass over the file.
    SourceLocation locate(std::ptrdiff_t offset) const {
        SourceLocation where;
        where.source = source_;
        const std::string& t = source_->text;
        const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)), t.size());
        const auto next = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), end);
        const std::size_t lineStart = *(next - 1);
        where.line = static_cast<std::uint32_t>(next - lineStarts_.begin());
        where.column = codePointCount(std::string_view(t).substr(lineStart, end - lineStart)) + 1;
        return where;
    }
    // pugixml gives an element's offset after its '<'.
    SourceLocation at(const pugi::xml_node& n) const { return locate(n.offset_debug() - 1); }

    std::optional<long long> integer(const pugi::xml_node& n, const std::string& what) {
        const std::string value = n.child_value();
        long long out = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), out);
        if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
            d_.error(at(n), fmt::format("{} is a whole number; got '{}'", what, value));
            return std::nullopt;
        }
        return out;
    }

    // Declared custom fields: FieldID to the field's name and alias.
    void readFieldNames(const pugi::xml_node& project) {
        for (long long k = 0; k < 10; ++k) fieldNames_[kText1FieldId + 3 * k] = {fmt::format("Text{}", k + 1), ""};
        for (const pugi::xml_node& a : children(child(project, "ExtendedAttributes"), "ExtendedAttribute")) {
            const std::string idText = text(a, "FieldID");
            long long id = 0;
            if (std::from_chars(idText.data(), idText.data() + idText.size(), id).ec != std::errc()) continue;
            std::string name = text(a, "FieldName");
            if (name.empty()) name = fieldNames_[id].first;
            fieldNames_[id] = {name, text(a, "Alias")};
        }
    }

    void readTasks(const pugi::xml_node& project, Schedule& schedule) {
        std::set<long long> uids;
        for (const pugi::xml_node& n : children(child(project, "Tasks"), "Task")) {
            ScheduleTask task;
            task.where = at(n);
            task.durationWhere = task.where;
            const pugi::xml_node uid = child(n, "UID");
            if (!uid) {
                d_.error(task.where, "a <Task> without its <UID>");
                continue;
            }
            std::optional<long long> u = integer(uid, "a task's UID");
            if (!u) continue;
            task.uid = *u;
            task.name = text(n, "Name");
            if (!uids.insert(task.uid).second) d_.error(at(uid), fmt::format("two tasks have UID {}", task.uid));
            if (const pugi::xml_node id = child(n, "ID")) task.id = integer(id, fmt::format("{}: its ID", task.label())).value_or(0);
            if (const pugi::xml_node level = child(n, "OutlineLevel"))
                task.outlineLevel = static_cast<int>(integer(level, fmt::format("{}: its OutlineLevel", task.label())).value_or(1));
            task.summary = text(n, "Summary") == "1";
            task.milestone = text(n, "Milestone") == "1";
            if (std::string(text(n, "IsNull")) == "1") continue;  // an empty row of the table
            if (const pugi::xml_node duration = child(n, "Duration")) {
                task.durationWhere = at(duration);
                const std::optional<double> seconds = parseIsoDuration(duration.child_value());
                if (!seconds || *seconds < 0.0)
                    d_.error(task.durationWhere,
                             fmt::format("{}: its Duration '{}' is not an ISO 8601 duration of at least 0 (like PT8H0M0S)", task.label(),
                                         duration.child_value()));
                else task.duration = *seconds;
            }
            for (const pugi::xml_node& link : children(n, "PredecessorLink")) readLink(link, task);
            for (const pugi::xml_node& a : children(n, "ExtendedAttribute")) {
                const std::string idText = text(a, "FieldID");
                long long id = 0;
                if (std::from_chars(idText.data(), idText.data() + idText.size(), id).ec != std::errc()) continue;
                auto it = fieldNames_.find(id);
                const std::string value = text(a, "Value");
                const std::string name = it != fieldNames_.end() ? it->second.first : fmt::format("Field{}", id);
                task.fields[name] = value;
                if (it != fieldNames_.end() && !it->second.second.empty()) task.fields[it->second.second] = value;
            }
            schedule.tasks.push_back(std::move(task));
        }
    }

    void readLink(const pugi::xml_node& n, ScheduleTask& task) {
        ScheduleLink link;
        link.where = at(n);
        const pugi::xml_node predecessor = child(n, "PredecessorUID");
        if (!predecessor) {
            d_.error(link.where, fmt::format("{}: a PredecessorLink without its PredecessorUID", task.label()));
            return;
        }
        std::optional<long long> uid = integer(predecessor, fmt::format("{}: a PredecessorUID", task.label()));
        if (!uid) return;
        link.predecessorUid = *uid;
        if (const pugi::xml_node type = child(n, "Type")) {
            std::optional<long long> t = integer(type, fmt::format("{}: a link's Type", task.label()));
            if (!t) return;
            if (*t < 0 || *t > 3) {
                d_.error(at(type), fmt::format("{}: a link's Type is 0 (FF), 1 (FS), 2 (SF) or 3 (SS); got {}", task.label(), *t));
                return;
            }
            link.type = static_cast<LinkType>(*t);
        }
        if (const pugi::xml_node lag = child(n, "LinkLag")) {
            // Tenths of a minute (LagFormat says only how MS Project shows it).
            const std::string value = lag.child_value();
            double tenths = 0.0;
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), tenths);
            const std::string format = text(n, "LagFormat");
            if (value.empty() || error != std::errc() || end != value.data() + value.size() || !std::isfinite(tenths)) {
                d_.error(at(lag), fmt::format("{}: a LinkLag is tenths of a minute; got '{}'", task.label(), value));
                return;
            }
            // LagFormat 19 to 20 (and their estimated forms 51, 52) are a percentage of the
            // predecessor's duration, which no lag in time can say.
            if (format == "19" || format == "20" || format == "51" || format == "52") {
                d_.error(at(lag),
                         fmt::format("{}: a lag given as a percentage of the predecessor's duration (LagFormat {}); rubicon takes "
                                     "lags in time",
                                     task.label(), format));
                return;
            }
            link.lag = tenths * 6.0;
            long long formatCode = 0;
            const auto [formatEnd, formatError] = std::from_chars(format.data(), format.data() + format.size(), formatCode);
            link.elapsed = formatError == std::errc() && formatEnd == format.data() + format.size() && elapsedLagFormat(formatCode);
        }
        task.predecessors.push_back(link);
    }

    void readResources(const pugi::xml_node& project, Schedule& schedule) {
        std::map<long long, std::size_t> taskAt;
        for (std::size_t i = 0; i < schedule.tasks.size(); ++i) taskAt.emplace(schedule.tasks[i].uid, i);
        for (const pugi::xml_node& n : children(child(project, "Resources"), "Resource")) {
            const pugi::xml_node uid = child(n, "UID");
            if (!uid) continue;
            std::optional<long long> u = integer(uid, "a resource's UID");
            if (!u) continue;
            schedule.resources.push_back({*u, text(n, "Name")});
        }
        for (const pugi::xml_node& n : children(child(project, "Assignments"), "Assignment")) {
            const pugi::xml_node taskUid = child(n, "TaskUID"), resourceUid = child(n, "ResourceUID");
            if (!taskUid || !resourceUid) continue;
            std::optional<long long> t = integer(taskUid, "an assignment's TaskUID");
            std::optional<long long> r = integer(resourceUid, "an assignment's ResourceUID");
            if (!t || !r) continue;
            ++schedule.assignments;
            if (*r < 0) continue;  // MS Project's "unassigned" resource (UID -65535)
            if (auto it = taskAt.find(*t); it != taskAt.end()) {
                schedule.tasks[it->second].resources.push_back(*r);
                schedule.tasks[it->second].assignmentsWhere.push_back(at(n));
            }
        }
    }

    void checkLinks(const Schedule& schedule) {
        std::set<long long> uids;
        for (const ScheduleTask& task : schedule.tasks) uids.insert(task.uid);
        for (const ScheduleTask& task : schedule.tasks)
            for (const ScheduleLink& link : task.predecessors) {
                if (link.predecessorUid == task.uid) d_.error(link.where, fmt::format("{} is linked to itself", task.label()));
                else if (!uids.count(link.predecessorUid))
                    d_.error(link.where, fmt::format("{}: its predecessor UID {} is no task of the file", task.label(), link.predecessorUid));
            }
    }

    std::shared_ptr<const SourceText> source_;
    std::vector<std::size_t> lineStarts_;
    Diagnostics d_;
    std::map<long long, std::pair<std::string, std::string>> fieldNames_;  // name, alias
};

}  // namespace

Schedule parseMsProject(const std::string& text, const fs::path& path) { return Reader(text, path).read(); }

Schedule readMsProject(const fs::path& path) {
    std::string text;
    try {
        text = io::readInput(path);
    } catch (const io::InputFault& e) {
        SourceLocation where;
        where.source = std::make_shared<SourceText>(SourceText{path.string(), ""});
        throw InputError(where, fmt::format("cannot read the schedule: {}", e.what()));
    }
    return parseMsProject(text, path);
}

}  // namespace rubicon::schedules
