#include "rubicon/studies/variants.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "rubicon/text/expression.hpp"

namespace rubicon::studies {

namespace {

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> segments;
    std::string::size_type start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (dot == std::string::npos) return segments;
        start = dot + 1;
    }
}

std::string joinedFrom(const std::vector<std::string>& segments, std::size_t from) {
    std::string s;
    for (std::size_t i = from; i < segments.size(); ++i) s += (i > from ? "." : "") + segments[i];
    return s;
}

std::string joined(const std::vector<std::string>& segments, std::size_t count) {
    std::string s;
    for (std::size_t i = 0; i < count; ++i) s += (i ? "." : "") + segments[i];
    return s.empty() ? std::string("the plan") : s;
}

// An element of a list (the tasks) is named by its id.
std::optional<std::string> elementId(const YAML::Node& element) {
    if (!element.IsMap()) return std::nullopt;
    const YAML::Node id = element["id"];
    if (!id || !id.IsScalar()) return std::nullopt;
    return id.Scalar();
}

// Uniform in [0, bound) from a 64-bit generator, the same on every standard library (unlike
// std::uniform_int_distribution): rejection of the biased top.
std::uint64_t uniformBelow(std::mt19937_64& random, std::uint64_t bound) {
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
    while (true) {
        const std::uint64_t r = random();
        if (r < limit) return r % bound;
    }
}

// Whether the rest of the path is there below `node` ('*': below any of its elements).
bool reaches(const YAML::Node& node, const std::vector<std::string>& segments, std::size_t at) {
    if (at == segments.size()) return true;
    const std::string& segment = segments[at];
    if (node.IsSequence()) {
        for (const YAML::Node& element : node)
            if ((segment == "*" || elementId(element) == segment) && reaches(element, segments, at + 1)) return true;
        return false;
    }
    if (node.IsMap()) {
        for (const auto& entry : node)
            if ((segment == "*" || entry.first.Scalar() == segment) && reaches(entry.second, segments, at + 1)) return true;
    }
    return false;
}

// Why a '*' matches nothing, with the nearest field its entries have.
std::string nothingMatches(const YAML::Node& node, const std::vector<std::string>& segments, std::size_t at, const std::string& path,
                           const std::string& where) {
    std::vector<std::string> fields;
    auto add = [&fields](const YAML::Node& child) {
        if (!child.IsMap()) return;
        for (const auto& entry : child)
            if (std::find(fields.begin(), fields.end(), entry.first.Scalar()) == fields.end()) fields.push_back(entry.first.Scalar());
    };
    if (node.IsSequence())
        for (const YAML::Node& element : node) add(element);
    else if (node.IsMap())
        for (const auto& entry : node) add(entry.second);
    const std::string rest = joinedFrom(segments, at + 1);
    std::string message = fmt::format("'*' in axis '{}' matches nothing: no entry of {} has {}", path, where, rest);
    if (at + 2 == segments.size())
        if (auto near = text::closestMatch(segments[at + 1], fields)) message += fmt::format("; did you mean '{}'?", *near);
    return message;
}

// Where a variant's value went in its text: the line of its key and of the value (1-based), the
// value's first column, and which axis and value it is.
struct Placed {
    std::uint32_t keyLine = 0, valueLine = 0, valueColumn = 0;
    std::size_t axis = 0;
};

}  // namespace

std::string variantName(std::uint64_t id) { return fmt::format("v{:06}", id); }

Variant variantOf(const Study& study, std::uint64_t id) {
    Variant v;
    v.id = id;
    v.choice.resize(study.axes.size());
    for (std::size_t k = study.axes.size(); k-- > 0;) {
        v.choice[k] = static_cast<std::size_t>(id % study.axes[k].values.size());
        id /= study.axes[k].values.size();
    }
    return v;
}

std::vector<Variant> studyVariants(const Study& study) {
    const std::uint64_t size = gridSize(study);
    std::vector<std::uint64_t> ids;
    if (!study.sample) {
        for (std::uint64_t id = 0; id < size; ++id) ids.push_back(id);
    } else {
        // Floyd's sampling: `count` distinct ids of the grid, whatever its size.
        std::mt19937_64 random(study.sample->seed);
        std::set<std::uint64_t> chosen;
        for (std::uint64_t j = size - study.sample->count; j < size; ++j) {
            const std::uint64_t t = uniformBelow(random, j + 1);
            if (!chosen.insert(t).second) chosen.insert(j);
        }
        ids.assign(chosen.begin(), chosen.end());
    }
    std::vector<Variant> variants;
    variants.reserve(ids.size());
    for (std::uint64_t id : ids) variants.push_back(variantOf(study, id));
    return variants;
}

struct VariantMaker::Impl {
    explicit Impl(const Study& s) : study(s) {}
    const Study& study;
    std::vector<std::shared_ptr<const text::YamlFile>> bases;  // as Study::bases
    std::vector<std::vector<std::string>> paths;
    // yaml-cpp promises nothing of threads that read one document: the base plan's tree and the
    // study's values are copied out one thread at a time; each variant's own tree is its thread's.
    mutable std::mutex copying;

    // Checks that the path leads somewhere in the base plan: every segment that is there, or one
    // that is not and is near none that is (a new field, for the loader to judge).
    void check(const YAML::Node& node, const std::vector<std::string>& segments, std::size_t at, const Axis& axis, Diagnostics& d) const {
        if (at == segments.size()) return;
        const std::string& segment = segments[at];
        const std::string where = joined(segments, at);
        if (node.IsMap()) {
            std::vector<std::string> keys;
            for (const auto& entry : node) keys.push_back(entry.first.Scalar());
            if (segment == "*") {
                // '*' stands for the entries that have the rest of the path: it adds no field.
                if (!reaches(node, segments, at)) d.error(axis.where, nothingMatches(node, segments, at, axis.path, where));
                return;
            }
            if (std::find(keys.begin(), keys.end(), segment) != keys.end()) {
                check(node[segment], segments, at + 1, axis, d);
                return;
            }
            if (auto near = text::closestMatch(segment, keys))
                d.error(axis.where, fmt::format("the base plan has no field '{}' in {}; did you mean '{}'?", segment, where, *near));
            return;  // a new field, and whatever is below it
        }
        if (node.IsSequence()) {
            std::vector<std::string> ids;
            for (const YAML::Node& element : node)
                if (auto id = elementId(element)) ids.push_back(*id);
            if (segment == "*") {
                if (!reaches(node, segments, at)) d.error(axis.where, nothingMatches(node, segments, at, axis.path, where));
                return;
            }
            for (const YAML::Node& element : node)
                if (elementId(element) == segment) {
                    check(element, segments, at + 1, axis, d);
                    return;
                }
            d.error(axis.where,
                    fmt::format("the base plan has no '{}' in {} (its elements are named by their id); {}", segment, where,
                                text::suggestion(segment, ids)));
            return;
        }
        if (!node) {
            d.error(axis.where, fmt::format("the base plan has no field '{}'", segment));
            return;
        }
        d.error(axis.where, fmt::format("{} is a single value in the base plan: it has no field '{}'", where, segment));
    }

    // Sets every field the path leads to (making the maps a new field needs).
    static void assign(YAML::Node node, const std::vector<std::string>& segments, std::size_t at, const YAML::Node& value) {
        const std::string& segment = segments[at];
        const bool last = at + 1 == segments.size();
        if (node.IsSequence()) {
            for (std::size_t i = 0; i < node.size(); ++i)
                if ((segment == "*" && reaches(node[i], segments, at + 1)) || (segment != "*" && elementId(node[i]) == segment)) {
                    if (last) node[i] = fresh(value);
                    else assign(node[i], segments, at + 1, value);
                }
            return;
        }
        if (segment == "*") {
            std::vector<std::string> keys;
            for (const auto& entry : node)
                if (reaches(entry.second, segments, at + 1)) keys.push_back(entry.first.Scalar());
            for (const std::string& key : keys) {
                if (last) node[key] = fresh(value);
                else assign(node[key], segments, at + 1, value);
            }
            return;
        }
        if (last) {
            node[segment] = fresh(value);
            return;
        }
        if (!node[segment] || !(node[segment].IsMap() || node[segment].IsSequence())) node[segment] = YAML::Node(YAML::NodeType::Map);
        assign(node[segment], segments, at + 1, value);
    }

    // A copy of the study's value, on one line of the variant's text.
    static YAML::Node fresh(const YAML::Node& value) {
        YAML::Node copy = YAML::Clone(value);
        if (copy.IsMap() || copy.IsSequence()) copy.SetStyle(YAML::EmitterStyle::Flow);
        return copy;
    }

    // Where the path's fields are in the variant's parsed text.
    static void locate(const text::YamlFile& file, const YAML::Node& node, const std::vector<std::string>& segments, std::size_t at, std::size_t axis,
                       std::vector<Placed>& placed) {
        const std::string& segment = segments[at];
        const bool last = at + 1 == segments.size();
        auto visit = [&](const YAML::Node& key, const YAML::Node& child) {
            if (last) {
                Placed p;
                p.keyLine = static_cast<std::uint32_t>((key ? key : child).Mark().line + 1);
                p.valueLine = static_cast<std::uint32_t>(child.Mark().line + 1);
                p.valueColumn = child.IsScalar() ? file.scalarStart(child).column : static_cast<std::uint32_t>(child.Mark().column + 1);
                p.axis = axis;
                placed.push_back(p);
            } else {
                locate(file, child, segments, at + 1, axis, placed);
            }
        };
        if (node.IsSequence()) {
            for (const YAML::Node& element : node)
                if (segment == "*" || elementId(element) == segment) visit(YAML::Node(), element);
        } else if (node.IsMap()) {
            for (const auto& entry : node)
                if (segment == "*" || entry.first.Scalar() == segment) visit(entry.first, entry.second);
        }
    }

    std::size_t baseOf(const Variant& variant) const { return study.baseAxis ? variant.choice[*study.baseAxis] : 0; }

    YAML::Node tree(const Variant& variant) const {
        const std::lock_guard lock(copying);
        YAML::Node root = YAML::Clone(bases[baseOf(variant)]->root());
        for (std::size_t k = 0; k < study.axes.size(); ++k)
            if (k != study.baseAxis) assign(root, paths[k], 0, study.axes[k].values[variant.choice[k]].node);
        return root;
    }

    std::string describe(const Variant& variant) const {
        std::string s;
        for (std::size_t k = 0; k < study.axes.size(); ++k)
            s += fmt::format("{}{} = {}", k ? ", " : "", study.axes[k].path, study.axes[k].values[variant.choice[k]].text);
        return s;
    }
};

VariantMaker::VariantMaker(const Study& study) : impl_(std::make_unique<Impl>(study)) {
    Diagnostics d;
    for (const auto& path : study.bases) {
        std::optional<text::YamlFile> base = text::YamlFile::load(path, d);
        if (base) impl_->bases.push_back(std::make_shared<const text::YamlFile>(std::move(*base)));
    }
    if (d.hasErrors()) throw InputError(std::move(d));
    for (std::size_t k = 0; k < study.axes.size(); ++k) {
        const Axis& axis = study.axes[k];
        impl_->paths.push_back(splitPath(axis.path));
        const auto& segments = impl_->paths.back();
        if (k == study.baseAxis) continue;
        if (std::any_of(segments.begin(), segments.end(), [](const std::string& s) { return s.empty(); })) {
            d.error(axis.where, fmt::format("the axis path '{}' has an empty field name", axis.path));
            continue;
        }
        // Against every plan a variant may start from; a problem is told once for the first that has it.
        for (const auto& base : impl_->bases) {
            Diagnostics one;
            impl_->check(base->root(), segments, 0, axis, one);
            if (one.hasErrors()) {
                for (const Diagnostic& e : one.all())
                    d.error(e.where, impl_->bases.size() > 1 ? fmt::format("{} ({})", e.message, base->source()->path) : e.message);
                break;
            }
        }
    }
    if (d.hasErrors()) throw InputError(std::move(d));
}

VariantMaker::~VariantMaker() = default;

std::string VariantMaker::text(const Variant& variant) const {
    const YAML::Node tree = impl_->tree(variant);
    YAML::Emitter out;
    out << tree;
    return std::string(out.c_str()) + "\n";
}

scenes::TaskPlan VariantMaker::load(const Variant& variant) const {
    const Study& study = impl_->study;
    // Named after the base plan, so that the plan's relative paths are read from its folder.
    auto source =
        std::make_shared<SourceText>(SourceText{study.bases[impl_->baseOf(variant)].string() + "#" + variantName(variant.id), text(variant)});
    Diagnostics d;
    std::optional<text::YamlFile> file = text::YamlFile::parse(source, d);
    if (!file) throw InputError(std::move(d));
    try {
        return scenes::loadTaskPlan(*file);
    } catch (const InputError& e) {
        std::vector<Placed> placed;
        for (std::size_t k = 0; k < study.axes.size(); ++k)
            if (k != study.baseAxis) Impl::locate(*file, file->root(), impl_->paths[k], 0, k, placed);
        std::multimap<std::uint32_t, const Placed*> byLine;
        for (const Placed& p : placed)
            for (std::uint32_t line = p.keyLine; line <= p.valueLine; ++line) byLine.emplace(line, &p);
        Diagnostics told;
        const std::string variantText = fmt::format(" (in variant {}: {})", variantName(variant.id), impl_->describe(variant));
        for (const Diagnostic& diagnostic : e.diagnostics().all()) {
            Diagnostic moved = diagnostic;
            auto it = diagnostic.where.source == source ? byLine.find(diagnostic.where.line) : byLine.end();
            if (it != byLine.end()) {
                const Placed& p = *it->second;
                const Axis& axis = study.axes[p.axis];
                const AxisValue& value = axis.values[variant.choice[p.axis]];
                // At the value itself where the error is in it (the same column within the scalar),
                // at the axis otherwise (a new field the loader does not know).
                if (diagnostic.where.line == p.valueLine && diagnostic.where.column >= p.valueColumn) {
                    moved.where = value.node.IsScalar() ? study.yaml->scalarStart(value.node) : value.where;
                    moved.where = moved.where.shifted(diagnostic.where.column - p.valueColumn, diagnostic.where.length);
                } else {
                    moved.where = axis.where;
                }
            }
            moved.message += diagnostic.severity == Severity::error ? variantText : "";
            if (moved.severity == Severity::error) told.error(moved.where, moved.message);
            else if (moved.severity == Severity::warning) told.warning(moved.where, moved.message);
            else told.note(moved.where, moved.message);
        }
        throw InputError(std::move(told));
    }
}

}  // namespace rubicon::studies
