#include "rubicon/studies/study_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>

#include <charconv>
#include <set>

#include "rubicon/io/input_file.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::studies {

namespace fs = std::filesystem;

const std::vector<std::string>& namedFigures() {
    static const std::vector<std::string> names{"makespan", "cost", "rejected", "waits", "utilisation", "tasks"};
    return names;
}

namespace {

// The value as one line of YAML: the scalar itself, or a sequence or mapping in flow style.
std::string valueText(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << node;
    return out.c_str();
}

std::optional<std::uint64_t> readCount(const text::YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& d) {
    if (node.IsScalar()) {
        const std::string& s = node.Scalar();
        std::uint64_t value = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        if (ec == std::errc() && end == s.data() + s.size()) return value;
    }
    d.error(file.locate(node), fmt::format("{} must be a whole number, 0 or more", what));
    return std::nullopt;
}

class StudyReader {
public:
    StudyReader(std::shared_ptr<const text::YamlFile> file, Diagnostics& d) : file_(std::move(file)), d_(d) {}

    void read(Study& study) {
        text::MapReader root(*file_, file_->root(), "the study", d_);
        if (!root.valid()) return;
        if (auto n = root.required("study")) study.name = text::readString(*file_, *n, "the study's name", d_).value_or("");
        root.optional("description");
        const auto base = root.optional("base");
        if (base)
            if (auto named = text::readString(*file_, *base, "the base plan", d_)) {
                study.baseText = *named;
                study.base = file_->directory() / *named;
            }
        if (auto n = root.required("axes")) readAxes(*n, study, root.keyLocation("axes"));
        readBases(study, base.has_value());
        if (auto n = root.optional("sample")) readSample(*n, study);
        if (auto n = root.optional("collect")) readCollect(*n, study);
        else
            for (const char* name : {"makespan", "cost", "rejected"}) study.collect.push_back({name, root.keyLocation("study")});
        root.finish();
        checkNames(study);
        checkGrid(study, root.keyLocation("axes"));
    }

private:
    void readAxes(const YAML::Node& node, Study& study, const SourceLocation& where) {
        if (!node.IsSequence()) {
            d_.error(file_->locate(node), "'axes' must be a list of axes, each {path: ..., values: [...]}");
            return;
        }
        if (node.size() == 0) d_.error(where, "the study has no axes: the grid is empty; give each axis a path and its values");
        std::set<std::string> paths;
        for (const YAML::Node& entry : node) {
            text::MapReader f(*file_, entry, "an axis", d_);
            if (!f.valid()) continue;
            Axis axis;
            axis.where = file_->locate(entry);
            if (auto p = f.required("path")) {
                axis.path = text::readString(*file_, *p, "an axis's path", d_).value_or("");
                axis.where = file_->locate(*p);
                if (!paths.insert(axis.path).second) d_.error(axis.where, fmt::format("the axis '{}' is given twice", axis.path));
            }
            axis.name = axis.path;
            if (auto n = f.optional("name")) axis.name = text::readString(*file_, *n, "an axis's name", d_).value_or(axis.path);
            if (auto v = f.required("values")) {
                if (!v->IsSequence()) {
                    d_.error(file_->locate(*v), fmt::format("the values of axis '{}' must be a list", axis.path));
                } else {
                    if (v->size() == 0) d_.error(file_->locate(*v), fmt::format("the axis '{}' has no values: the grid is empty", axis.path));
                    std::set<std::string> seen;
                    for (const YAML::Node& value : *v) {
                        AxisValue a{value, valueText(value), file_->locate(value)};
                        if (!seen.insert(a.text).second)
                            d_.error(a.where, fmt::format("the value '{}' is given twice on axis '{}'", a.text, axis.path));
                        axis.values.push_back(std::move(a));
                    }
                }
            }
            f.finish();
            study.axes.push_back(std::move(axis));
        }
    }

    // The plans the variants start from: the base plan, or each value of the axis 'base'.
    void readBases(Study& study, bool hasBase) {
        for (std::size_t k = 0; k < study.axes.size(); ++k) {
            if (study.axes[k].path != kBaseAxis) continue;
            study.baseAxis = k;
            for (const AxisValue& v : study.axes[k].values) {
                if (!v.node.IsScalar()) {
                    d_.error(v.where, "a value of the axis 'base' is a plan file, relative to the study file's folder");
                    continue;
                }
                study.bases.push_back(file_->directory() / v.node.Scalar());
            }
        }
        if (study.baseAxis && hasBase)
            d_.error(study.axes[*study.baseAxis].where, "the study has a 'base' and an axis 'base': give the plans on the axis alone");
        else if (!study.baseAxis && !hasBase)
            d_.error(file_->locate(file_->root()),
                     "the study needs a base plan: 'base: PLAN', or an axis whose path is 'base' and whose values are plans");
        else if (!study.baseAxis) study.bases.push_back(study.base);
    }

    void readSample(const YAML::Node& node, Study& study) {
        text::MapReader f(*file_, node, "the sample", d_);
        if (!f.valid()) return;
        Sample sample;
        sample.where = file_->locate(node);
        if (auto n = f.required("count")) {
            sample.where = file_->locate(*n);
            sample.count = readCount(*file_, *n, "the sample's count", d_).value_or(0);
            if (sample.count == 0) d_.error(sample.where, "the sample's count must be at least 1");
        }
        if (auto n = f.required("seed")) sample.seed = readCount(*file_, *n, "the sample's seed", d_).value_or(0);
        f.finish();
        study.sample = sample;
    }

    void readCollect(const YAML::Node& node, Study& study) {
        if (!node.IsSequence() || node.size() == 0) {
            d_.error(file_->locate(node),
                     fmt::format("'collect' must be a list of figures: {}, or a field of report.json by its path", fmt::join(namedFigures(), ", ")));
            return;
        }
        std::set<std::string> seen;
        for (const YAML::Node& entry : node) {
            auto name = text::readString(*file_, entry, "a figure to collect", d_);
            if (!name) continue;
            const SourceLocation where = file_->locate(entry);
            const auto& named = namedFigures();
            // A field of report.json has a path ("totals.waited_s"); a single word must be one of the named figures.
            if (name->find('.') == std::string::npos && std::find(named.begin(), named.end(), *name) == named.end()) {
                d_.error(where, fmt::format("unknown figure '{}'; {}", *name, text::suggestion(*name, named)));
                continue;
            }
            if (!seen.insert(*name).second) d_.error(where, fmt::format("the figure '{}' is collected twice", *name));
            study.collect.push_back({*name, where});
        }
    }

    void checkNames(const Study& study) {
        std::set<std::string> columns{"variant"};
        for (const Figure& f : study.collect) columns.insert(f.name);
        for (const Axis& a : study.axes)
            if (!a.name.empty() && !columns.insert(a.name).second)
                d_.error(a.where, fmt::format("the axis's column '{}' is another column's name too; give the axis a 'name'", a.name));
    }

    void checkGrid(const Study& study, const SourceLocation& axesAt) {
        const std::uint64_t size = gridSize(study);
        if (size == 0) return;  // reported with the axis
        if (size > kMaxVariants && !study.sample)
            d_.error(axesAt, fmt::format("the grid has {} variants, more than the {} a study runs; give a 'sample'", size, kMaxVariants));
        if (study.sample && study.sample->count > size)
            d_.error(study.sample->where,
                     fmt::format("a sample of {} is larger than the grid of {} variant{}", study.sample->count, size, size == 1 ? "" : "s"));
        if (study.sample && study.sample->count > kMaxVariants)
            d_.error(study.sample->where, fmt::format("a sample of {} is more than the {} variants a study runs", study.sample->count, kMaxVariants));
    }

    std::shared_ptr<const text::YamlFile> file_;
    Diagnostics& d_;
};

}  // namespace

std::uint64_t gridSize(const Study& study) {
    if (study.axes.empty()) return 0;
    std::uint64_t size = 1;
    for (const Axis& a : study.axes) {
        if (a.values.empty()) return 0;
        // Saturates: a grid too large to count is larger than any study.
        size =
            size > std::numeric_limits<std::uint64_t>::max() / a.values.size() ? std::numeric_limits<std::uint64_t>::max() : size * a.values.size();
    }
    return size;
}

Study loadStudy(const fs::path& path) {
    Diagnostics d;
    std::optional<text::YamlFile> file = text::YamlFile::load(path, d);
    if (!file) throw InputError(std::move(d));
    Study study;
    study.file = path;
    study.yaml = std::make_shared<const text::YamlFile>(std::move(*file));
    StudyReader(study.yaml, d).read(study);
    if (d.hasErrors()) throw InputError(std::move(d));
    io::Hasher hasher;
    hasher.part("study", study.yaml->source()->text);
    for (std::size_t b = 0; b < study.bases.size(); ++b) {
        try {
            hasher.part("base", io::readInput(study.bases[b], text::kMaxInputBytes));
        } catch (const io::InputFault& e) {
            const SourceLocation where =
                study.baseAxis ? study.axes[*study.baseAxis].values[b].where : study.yaml->locate(study.yaml->root()["base"]);
            d.error(where, fmt::format("the base plan '{}': {}", study.bases[b].string(), e.what()));
        }
    }
    if (d.hasErrors()) throw InputError(std::move(d));
    study.hash = hasher.digest();
    return study;
}

}  // namespace rubicon::studies
