#include "rubicon/robots/robot_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "robot_loader.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/text/transform_text.hpp"

namespace rubicon::robots {

using engine::Axis;
using engine::ParameterSpec;
using engine::TransformId;
using text::MapReader;
using text::YamlFile;

namespace detail {

namespace {
// Splits "tool.x_step" into ("tool.x", "step"); "x" into ("x", "").
std::pair<std::string, std::string> splitSuffix(const std::string& name) {
    for (const char* suffix : {"_step", "_initial"}) {
        const std::string s(suffix);
        if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
            return {name.substr(0, name.size() - s.size()), s.substr(1)};
    }
    return {name, ""};
}
}  // namespace

std::vector<std::string> RobotLoader::knownNames() const {
    std::vector<std::string> names;
    for (const text::NamedConstant& c : constants) names.push_back(c.name);
    for (const ParameterSpec& p : def.parameters) {
        const std::string bare(engine::name(p.axis));
        for (const std::string& base : {bare, p.qualifiedName()}) {
            names.push_back(base);
            names.push_back(base + "_step");
            names.push_back(base + "_initial");
        }
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

text::NameResolver RobotLoader::parameterResolver() const {
    return [this](const text::ExprNode& node, Diagnostics& diagnostics) -> std::optional<text::NameBinding> {
        if (const text::NamedConstant* c = text::findConstant(constants, node.name)) return text::NameBinding::constantValue(c->value, c->dimension);
        const auto [parameterName, suffix] = splitSuffix(node.name);
        std::vector<std::size_t> matches;
        for (std::size_t i = 0; i < def.parameters.size(); ++i) {
            const ParameterSpec& p = def.parameters[i];
            if (p.qualifiedName() == parameterName || engine::name(p.axis) == parameterName) matches.push_back(i);
        }
        if (matches.size() > 1) {
            diagnostics.error(node.where,
                              fmt::format("'{}' is ambiguous: the base and the tool both have it; write "
                                          "'base.{}' or 'tool.{}'",
                                          node.name, node.name, node.name));
            return std::nullopt;
        }
        if (matches.empty()) {
            for (const std::string& broken : brokenParameters) {
                const auto dot = broken.find('.');
                if (broken == parameterName || broken.substr(dot + 1) == parameterName) return std::nullopt;
            }
            diagnostics.error(node.where, fmt::format("unknown name '{}'; {}", node.name, text::suggestion(node.name, knownNames())));
            return std::nullopt;
        }
        const std::size_t p = matches.front();
        const engine::SlotLayout layout{static_cast<std::uint32_t>(def.parameters.size())};
        const units::Dimension dimension = def.parameters[p].angular() ? units::angle : units::length;
        if (suffix == "step") return text::NameBinding{layout.step(p), dimension};
        if (suffix == "initial") return text::NameBinding{layout.initial(p), dimension};
        return text::NameBinding{layout.value(p), dimension};
    };
}

void RobotLoader::readParameters(TransformId transform, const YAML::Node& node) {
    const std::string where = fmt::format("'{}.parameters'", engine::name(transform));
    MapReader map(file, node, where, d);
    if (!map.valid()) return;
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        const std::string axisName = text::canonicalName(key.Scalar());
        std::optional<Axis> axis = engine::axisFromName(axisName);
        if (!axis) {
            d.error(file.locate(key), fmt::format("unknown parameter '{}'; expected x, y, z, psi, phi or theta{}", key.Scalar(), [&] {
                        auto best = text::closestMatch(axisName, {"x", "y", "z", "psi", "phi", "theta"});
                        return best ? fmt::format(" (did you mean '{}'?)", *best) : std::string();
                    }()));
            continue;
        }
        ParameterSpec p;
        p.transform = transform;
        p.axis = *axis;
        p.where = file.locate(key);
        const std::string qualified = p.qualifiedName();
        MapReader fields(file, value, fmt::format("parameter {}", qualified), d);
        if (!fields.valid()) continue;
        const units::Dimension dimension = p.angular() ? units::angle : units::length;
        std::map<std::string, SourceLocation> valueAt;
        auto quantity = [&](std::string_view field) -> std::optional<double> {
            std::optional<YAML::Node> n = fields.required(field);
            if (!n) return std::nullopt;
            valueAt[std::string(field)] = file.locate(*n);
            return text::readQuantity(file, *n, dimension, defaults, fmt::format("{} of {}", field, qualified), d, &constants);
        };
        std::optional<double> initial = quantity("initial");
        std::optional<double> step = quantity("step");
        std::optional<double> minimum = quantity("min");
        std::optional<double> maximum = quantity("max");
        fields.finish();
        if (!initial || !step || !minimum || !maximum) {
            brokenParameters.push_back(qualified);
            continue;
        }
        p.initial = *initial;
        p.step = *step;
        p.minimum = *minimum;
        p.maximum = *maximum;
        bool ok = true;
        if (p.step < 0.0) {
            d.error(valueAt["step"],
                    fmt::format("step of {} is {}; a step must not be negative (its sign is "
                                "chosen when it is taken)",
                                qualified, engine::formatValue(p, p.step)));
            ok = false;
        }
        if (p.minimum > p.maximum) {
            d.error(valueAt["min"],
                    fmt::format("min of {} ({}) is greater than its max ({})", qualified, engine::formatValue(p, p.minimum),
                                engine::formatValue(p, p.maximum)));
            ok = false;
        } else if (p.initial < p.minimum || p.initial > p.maximum) {
            d.error(valueAt["initial"],
                    fmt::format("initial value of {} ({}) is outside its limits [{}, {}]", qualified, engine::formatValue(p, p.initial),
                                engine::formatValue(p, p.minimum), engine::formatValue(p, p.maximum)));
            ok = false;
        }
        const bool duplicate = std::any_of(def.parameters.begin(), def.parameters.end(),
                                           [&](const ParameterSpec& q) { return q.transform == p.transform && q.axis == p.axis; });
        if (duplicate) {
            d.error(file.locate(key), fmt::format("parameter {} is given twice (ψ, ϕ, θ are psi, phi, theta)", qualified));
            ok = false;
        }
        if (ok) def.parameters.push_back(p);
        else brokenParameters.push_back(qualified);
    }
    map.finish();
}

namespace {
// A dimension's value in the unit its messages use.
std::string shownIn(units::Dimension kind, double value) {
    if (kind == units::angle) return fmt::format("{:g} deg", value / units::degree);
    if (kind == units::mass) return fmt::format("{:g} t", value / units::tonne);
    if (kind == units::time) return fmt::format("{:g} s", value);
    if (kind == units::length) return fmt::format("{:g} m", value);
    return fmt::format("{:g}", value);
}
}  // namespace

void RobotLoader::readDimensions(const std::optional<YAML::Node>& node, const Configuration& configuration) {
    struct Declared {
        text::NamedConstant constant;
        double minimum = 0.0, maximum = 0.0;
    };
    std::vector<Declared> declared;
    if (node) {
        MapReader map(file, *node, "'dimensions'", d);
        if (map.valid()) {
            for (const auto& [key, value] : map.entries()) {
                map.optional(key.Scalar());
                const std::string name = key.Scalar();
                const std::string canonical = text::canonicalName(name);
                const bool identifier = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                    std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
                if (!identifier) {
                    d.error(file.locate(key),
                            fmt::format("a dimension's name is a word of letters, digits and '_' (like 'height' or "
                                        "'jib_length'); '{}' is not",
                                        name));
                    continue;
                }
                if (engine::axisFromName(canonical) || name.ends_with("_step") || name.ends_with("_initial")) {
                    d.error(file.locate(key),
                            fmt::format("'{}' is the name of a parameter (or of its step or initial value); give the "
                                        "dimension another name",
                                        name));
                    continue;
                }
                MapReader fields(file, value, fmt::format("dimension '{}'", name), d);
                if (!fields.valid()) continue;
                // Its kind is that of its default's unit: a length unless the default says otherwise.
                std::optional<units::Dimension> kind;
                std::optional<YAML::Node> defaultNode = fields.required("default");
                if (defaultNode) {
                    Diagnostics lexing;
                    for (const text::Token& t : text::scalarTokens(file, *defaultNode, lexing))
                        if (t.kind == text::TokenKind::number && t.unit) kind = t.unit->dimension;
                }
                const units::Dimension dimension = kind.value_or(units::length);
                auto quantity = [&](std::optional<YAML::Node> n, std::string_view field) -> std::optional<double> {
                    if (!n) return std::nullopt;
                    return text::readQuantity(file, *n, dimension, defaults, fmt::format("the {} of dimension '{}'", field, name), d);
                };
                std::optional<double> byDefault = quantity(defaultNode, "default");
                std::optional<double> minimum = quantity(fields.required("min"), "min");
                std::optional<double> maximum = quantity(fields.required("max"), "max");
                if (auto about = fields.optional("description")) text::readString(file, *about, "a dimension's description", d);
                fields.finish();
                if (!byDefault || !minimum || !maximum) continue;
                if (*minimum > *maximum) {
                    d.error(file.locate(key),
                            fmt::format("the min of dimension '{}' ({}) is greater than its max ({})", name, shownIn(dimension, *minimum),
                                        shownIn(dimension, *maximum)));
                    continue;
                }
                if (*byDefault < *minimum || *byDefault > *maximum) {
                    d.error(file.locate(*defaultNode),
                            fmt::format("the default of dimension '{}' ({}) is outside its range [{}, {}]", name, shownIn(dimension, *byDefault),
                                        shownIn(dimension, *minimum), shownIn(dimension, *maximum)));
                    continue;
                }
                if (text::findConstant(constants, name)) continue;  // a duplicate key is reported by the YAML reader
                declared.push_back({{name, *byDefault, dimension}, *minimum, *maximum});
                constants.push_back(declared.back().constant);
            }
            map.finish();
        }
    }
    // The plan's settings.
    std::vector<std::string> names;
    for (const text::NamedConstant& c : constants) names.push_back(c.name);
    std::vector<bool> set(constants.size(), false);
    for (const DimensionSetting& setting : configuration) {
        const auto it = std::find(names.begin(), names.end(), setting.name);
        if (it == names.end()) {
            d.error(setting.nameWhere,
                    names.empty()
                        ? fmt::format("robot file '{}' declares no dimensions, so it has none called '{}' to set", file.source()->path, setting.name)
                        : fmt::format("robot file '{}' has no dimension '{}'; {}", file.source()->path, setting.name,
                                      text::suggestion(setting.name, names)));
            continue;
        }
        const std::size_t i = static_cast<std::size_t>(it - names.begin());
        const Declared& dim = declared[i];
        const units::Dimension kind = dim.constant.dimension;
        if (setting.unit && *setting.unit != kind) {
            d.error(setting.where,
                    fmt::format("dimension '{}' is {}, not {}", setting.name, units::describeWithArticle(kind),
                                units::describeWithArticle(*setting.unit)));
            continue;
        }
        const double value = setting.unit ? setting.value : setting.value * setting.defaults.factorFor(kind);
        if (!std::isfinite(value) || value < dim.minimum || value > dim.maximum) {
            d.error(setting.where,
                    fmt::format("dimension '{}' = {} is outside its range [{}, {}] (robot file '{}')", setting.name, shownIn(kind, value),
                                shownIn(kind, dim.minimum), shownIn(kind, dim.maximum), file.source()->path));
            continue;
        }
        if (set[i]) {
            d.error(setting.nameWhere, fmt::format("dimension '{}' is set twice", setting.name));
            continue;
        }
        set[i] = true;
        constants[i].value = value;
    }
    for (std::size_t i = 0; i < constants.size(); ++i)
        def.dimensions.push_back({constants[i].name, constants[i].value, declared[i].minimum, declared[i].maximum, constants[i].dimension, set[i]});
}

void RobotLoader::readRules(const YAML::Node& node) {
    if (!node.IsSequence()) {
        d.error(file.locate(node), "'rules' must be a list of rules like 'x <- x + x_step * cos(theta)'");
        return;
    }
    for (const YAML::Node& item : node) {
        if (!item.IsScalar()) {
            d.error(file.locate(item), "a rule must be written as text, like 'x <- x + x_step * cos(theta)'");
            continue;
        }
        text::TokenStream tokens(text::scalarTokens(file, item, d), d);
        const text::Token* target = tokens.expect(text::TokenKind::identifier, "the parameter the rule sets");
        if (!target) continue;
        const text::Token* arrow = tokens.expect(text::TokenKind::arrow, "'<-' after the rule's parameter");
        if (!arrow) continue;
        std::optional<text::ExprNode> expression = text::parseExpression(tokens);
        if (!expression) continue;
        if (!tokens.at(text::TokenKind::end)) {
            d.error(tokens.peek().where, fmt::format("expected an operator or the end of the rule, found {}", text::quoted(tokens.peek())));
            continue;
        }
        text::ExprNode targetNode;
        targetNode.kind = text::ExprNode::Kind::name;
        targetNode.name = target->name;
        targetNode.where = target->where;
        std::optional<text::NameBinding> binding = parameterResolver()(targetNode, d);
        if (!binding) continue;
        const engine::SlotLayout layout{static_cast<std::uint32_t>(def.parameters.size())};
        if (binding->slot >= layout.initial(0)) {
            d.error(target->where, fmt::format("a rule sets a parameter; '{}' is not one", target->raw));
            continue;
        }
        const std::size_t p = binding->slot;
        std::optional<text::CompiledExpression> compiled = text::compileExpression(*expression, parameterResolver(), defaults, binding->dimension, d);
        if (!compiled) continue;
        const bool twice = std::any_of(def.rules.begin(), def.rules.end(), [&](const engine::MotionRule& r) { return r.target == p; });
        if (twice) {
            d.error(target->where, fmt::format("{} already has a rule; a parameter has at most one", def.parameters[p].qualifiedName()));
            continue;
        }
        engine::MotionRule rule;
        rule.target = p;
        rule.expression = std::move(compiled->expression);
        rule.text = item.Scalar();
        rule.where = file.locate(item);
        def.rules.push_back(std::move(rule));
    }
}

namespace {
// translate(x, y, z) * rotate_z(theta) * rotate_y(phi) * rotate_x(psi) over the parameters the
// transform has (the paper's convention for a free body: fixed-axis rotations X, then Y, then Z).
std::vector<engine::ElementaryTransform> defaultChain(const engine::RobotDefinition& def, TransformId transform) {
    const engine::SlotLayout layout{static_cast<std::uint32_t>(def.parameters.size())};
    auto slotOf = [&](Axis axis) -> engine::Expression {
        for (std::size_t i = 0; i < def.parameters.size(); ++i)
            if (def.parameters[i].transform == transform && def.parameters[i].axis == axis) return engine::Expression::slotValue(layout.value(i));
        return engine::Expression::constant(0.0);
    };
    using Kind = engine::ElementaryTransform::Kind;
    std::vector<engine::ElementaryTransform> chain;
    chain.push_back({Kind::translate, {slotOf(Axis::x), slotOf(Axis::y), slotOf(Axis::z)}});
    chain.push_back({Kind::rotate_z, {slotOf(Axis::theta), {}, {}}});
    chain.push_back({Kind::rotate_y, {slotOf(Axis::phi), {}, {}}});
    chain.push_back({Kind::rotate_x, {slotOf(Axis::psi), {}, {}}});
    return chain;
}
}  // namespace

void RobotLoader::readFrames(const std::optional<YAML::Node>& base, const std::optional<YAML::Node>& tool, const std::optional<YAML::Node>& named) {
    auto transformOf = [&](const std::optional<YAML::Node>& transform, TransformId id, engine::FrameSpec& frame) {
        if (!transform) {
            frame.chain = defaultChain(def, id);
            return;
        }
        std::optional<text::TransformText> t = text::readTransform(file, *transform, false, parameterResolver(), defaults, d);
        if (t) frame.chain = std::move(t->chain);
        frame.where = file.locate(*transform);
    };
    engine::FrameSpec baseFrame{"base", std::nullopt, {}, {}};
    transformOf(base, TransformId::base, baseFrame);
    engine::FrameSpec toolFrame{"tool", engine::RobotModel::baseFrame, {}, {}};
    transformOf(tool, TransformId::tool, toolFrame);
    def.frames.push_back(std::move(baseFrame));
    def.frames.push_back(std::move(toolFrame));
    frameNames = {"base", "tool"};
    if (!named) return;

    MapReader map(file, *named, "'frames'", d);
    if (!map.valid()) return;
    std::vector<std::pair<std::string, SourceLocation>> parents;
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        const std::string name = key.Scalar();
        if (name == "base" || name == "tool" || name == "universal") {
            d.error(file.locate(key), fmt::format("'{}' is a built-in frame and cannot be redefined", name));
            continue;
        }
        std::optional<text::TransformText> t = text::readTransform(file, value, true, parameterResolver(), defaults, d);
        if (!t) continue;
        engine::FrameSpec frame;
        frame.name = name;
        frame.chain = std::move(t->chain);
        frame.where = file.locate(key);
        parents.emplace_back(t->parent.value_or("base"), t->parent ? t->parentWhere : frame.where);
        def.frames.push_back(std::move(frame));
        frameNames.push_back(name);
    }
    map.finish();
    // Parents are resolved once every name is known, so frames may be listed in any order.
    for (std::size_t i = 0; i < parents.size(); ++i) {
        engine::FrameSpec& frame = def.frames[i + 2];
        const auto& [parentName, where] = parents[i];
        auto it = std::find(frameNames.begin(), frameNames.end(), parentName);
        if (it == frameNames.end()) {
            d.error(where, fmt::format("unknown frame '{}'; {}", parentName, text::suggestion(parentName, frameNames)));
            continue;
        }
        frame.parent = static_cast<std::size_t>(it - frameNames.begin());
    }
    // A frame may not be its own ancestor.
    for (std::size_t i = 2; i < def.frames.size(); ++i) {
        std::size_t current = i;
        for (std::size_t hops = 0; def.frames[current].parent && hops <= def.frames.size(); ++hops) {
            current = *def.frames[current].parent;
            if (current == i) {
                d.error(def.frames[i].where, fmt::format("frame '{}' is its own ancestor", def.frames[i].name));
                def.frames[i].parent = engine::RobotModel::baseFrame;
                break;
            }
        }
    }
}

void RobotLoader::readLoad(const YAML::Node& node) {
    MapReader map(file, node, "'load'", d);
    if (!map.valid()) return;
    engine::LoadSpec load;
    load.where = file.locate(node);
    bool ok = true;
    if (std::optional<YAML::Node> frame = map.optional("frame")) {
        std::optional<std::string> name = text::readString(file, *frame, "load.frame", d);
        auto it = name ? std::find(frameNames.begin(), frameNames.end(), *name) : frameNames.end();
        if (name && it == frameNames.end()) {
            d.error(file.locate(*frame), fmt::format("unknown frame '{}'; {}", *name, text::suggestion(*name, frameNames)));
            ok = false;
        } else if (name) {
            load.frame = static_cast<std::size_t>(it - frameNames.begin());
        }
    }
    if (std::optional<YAML::Node> max = map.required("max")) {
        std::optional<double> m = text::readQuantity(file, *max, units::mass, defaults, "load.max", d, &constants);
        if (m && *m <= 0.0) {
            d.error(file.locate(*max), "load.max must be positive");
            ok = false;
        }
        if (m) load.maximumMass = *m;
        ok = ok && m;
    } else {
        ok = false;
    }
    if (std::optional<YAML::Node> rigging = map.optional("rigging")) {
        std::optional<double> m = text::readQuantity(file, *rigging, units::mass, defaults, "load.rigging", d, &constants);
        if (m && (*m < 0.0 || (load.maximumMass > 0.0 && *m >= load.maximumMass))) {
            d.error(
                file.locate(*rigging),
                fmt::format("load.rigging (hook block, slings) must be at least 0 and below load.max ({:g} kg); got {:g} kg", load.maximumMass, *m));
            ok = false;
        } else if (m) {
            load.riggingMass = *m + 0.0;
        }
        ok = ok && m;
    }
    if (std::optional<YAML::Node> chart = map.optional("chart")) {
        if (!chart->IsSequence() || chart->size() == 0) {
            d.error(file.locate(*chart), "load.chart must be a list of [radius, capacity] pairs, like [[2.5 m, 16 t], [50 m, 6 t]]");
            ok = false;
        } else {
            for (const YAML::Node& point : *chart) {
                if (!point.IsSequence() || point.size() != 2) {
                    d.error(file.locate(point), "a load-chart point is [radius, capacity], like [20 m, 16 t]");
                    ok = false;
                    continue;
                }
                std::optional<double> r = text::readQuantity(file, point[0], units::length, defaults, "a chart radius", d, &constants);
                std::optional<double> c = text::readQuantity(file, point[1], units::mass, defaults, "a chart capacity", d, &constants);
                if (!r || !c) {
                    ok = false;
                    continue;
                }
                if (!load.chart.empty() && *r <= load.chart.back().radius) {
                    d.error(file.locate(point[0]), "load-chart radii must increase from one point to the next");
                    ok = false;
                }
                if (*c < 0.0) {
                    d.error(file.locate(point[1]), "a chart capacity must not be negative");
                    ok = false;
                }
                load.chart.push_back({*r, *c});
            }
        }
    }
    map.finish();
    if (ok) def.load = load;
}

}  // namespace detail

namespace detail {

void RobotLoader::readGoals(const YAML::Node& node) {
    MapReader map(file, node, "'goals'", d);
    if (!map.valid()) return;
    const std::size_t n = def.parameters.size();
    const engine::GoalSlots layout{static_cast<std::uint32_t>(n)};
    std::vector<std::optional<engine::Expression>> formulas(n);
    // Names: the parameters (their current values) and the target tool pose in the base frame.
    const text::NameResolver parameters = parameterResolver();
    text::NameResolver names = [&](const text::ExprNode& name, Diagnostics& diagnostics) -> std::optional<text::NameBinding> {
        if (name.name == "target.x") return text::NameBinding{layout.targetX(), units::length};
        if (name.name == "target.y") return text::NameBinding{layout.targetY(), units::length};
        if (name.name == "target.z") return text::NameBinding{layout.targetZ(), units::length};
        if (name.name == "target.yaw") return text::NameBinding{layout.targetYaw(), units::angle};
        std::optional<text::NameBinding> b = parameters(name, diagnostics);
        if (b && b->slot >= n) {
            diagnostics.error(name.where,
                              fmt::format("a goal formula reads the parameters and target.x, target.y, target.z, "
                                          "target.yaw; '{}' is not one of them",
                                          name.name));
            return std::nullopt;
        }
        return b;
    };
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        text::ExprNode keyNode;
        keyNode.kind = text::ExprNode::Kind::name;
        keyNode.name = text::canonicalName(key.Scalar());
        keyNode.where = file.locate(key);
        std::optional<text::NameBinding> target = parameters(keyNode, d);
        if (!target) continue;
        if (target->slot >= n) {
            d.error(file.locate(key), fmt::format("'{}' is not a parameter", key.Scalar()));
            continue;
        }
        if (!value.IsScalar()) {
            d.error(file.locate(value), "a goal formula is written as text, like 'atan2(target.y, target.x)'");
            continue;
        }
        text::TokenStream tokens(text::scalarTokens(file, value, d), d);
        std::optional<text::ExprNode> expression = text::parseExpression(tokens);
        if (!expression) continue;
        if (!tokens.at(text::TokenKind::end)) {
            d.error(tokens.peek().where, fmt::format("expected an operator or the end of the formula, found {}", text::quoted(tokens.peek())));
            continue;
        }
        std::optional<text::CompiledExpression> compiled = text::compileExpression(*expression, names, defaults, target->dimension, d);
        if (compiled) formulas[target->slot] = std::move(compiled->expression);
    }
    map.finish();
    // A closed form must give every parameter that moves.
    for (std::size_t p = 0; p < n; ++p) {
        const bool ruled = std::any_of(def.rules.begin(), def.rules.end(), [&](const engine::MotionRule& r) { return r.target == p; });
        if ((def.parameters[p].steppable() || ruled) && !formulas[p])
            d.error(file.locate(node),
                    fmt::format("'goals' gives no formula for {}, which moves; give one for every "
                                "parameter that moves, or leave 'goals' out for numerical inverse kinematics",
                                def.parameters[p].qualifiedName()));
    }
    def.goalFormulas = std::move(formulas);
}

}  // namespace detail

std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path, Diagnostics& diagnostics,
                                                        const Configuration& configuration) {
    Diagnostics d;
    std::optional<YamlFile> file = YamlFile::load(path, d);
    if (!file) {
        diagnostics.append(d);
        return nullptr;
    }
    return loadRobotFile(*file, diagnostics, configuration);
}

std::shared_ptr<const engine::RobotModel> loadRobotFile(const text::YamlFile& parsed, Diagnostics& diagnostics, const Configuration& configuration) {
    Diagnostics d;
    const YamlFile* file = &parsed;
    MapReader root(*file, file->root(), "a robot file", d);
    if (!root.valid()) {
        diagnostics.append(d);
        return nullptr;
    }
    detail::RobotLoader loader{*file, d, {}, {}, {}, {}, {}};
    engine::RobotDefinition& def = loader.def;
    def.where = file->locate(file->root());
    if (auto n = root.required("robot")) def.name = text::readString(*file, *n, "'robot' (the robot's name)", d).value_or("");
    if (auto n = root.optional("kind")) def.kind = text::readString(*file, *n, "'kind'", d).value_or("");
    if (auto n = root.optional("description")) def.description = text::readString(*file, *n, "'description'", d).value_or("");
    if (auto n = root.optional("sources")) {
        if (!n->IsSequence()) d.error(file->locate(*n), "'sources' must be a list of strings");
        else
            for (const YAML::Node& s : *n)
                if (auto text = text::readString(*file, s, "a source", d)) def.sources.push_back(*text);
    }
    loader.defaults = text::readDefaultUnits(*file, root.optional("units"), d);
    loader.readDimensions(root.optional("dimensions"), configuration);
    if (auto n = root.optional("time_step")) {
        if (auto dt = text::readQuantity(*file, *n, units::time, loader.defaults, "'time_step'", d, &loader.constants)) {
            if (*dt <= 0.0) d.error(file->locate(*n), "'time_step' must be positive");
            else if (*dt > kMaxTimeStep)
                d.error(file->locate(*n),
                        fmt::format("'time_step' is {:g} s; rubicon takes time steps of at most {:g} s (an hour)", *dt, kMaxTimeStep));
            else def.timeStep = *dt;
        }
    }
    std::optional<YAML::Node> baseTransform, toolTransform;
    for (TransformId id : {TransformId::base, TransformId::tool}) {
        const std::string key(engine::name(id));
        std::optional<YAML::Node> section = root.optional(key);
        if (!section) continue;
        MapReader map(*file, *section, fmt::format("'{}'", key), d);
        if (!map.valid()) continue;
        if (auto params = map.optional("parameters")) loader.readParameters(id, *params);
        (id == TransformId::base ? baseTransform : toolTransform) = map.optional("transform");
        map.finish();
    }
    if (auto rules = root.optional("rules")) loader.readRules(*rules);
    loader.readFrames(baseTransform, toolTransform, root.optional("frames"));
    if (auto parts = root.required("parts")) loader.readParts(*parts);
    if (auto load = root.optional("load")) loader.readLoad(*load);
    if (auto goals = root.optional("goals")) loader.readGoals(*goals);
    root.finish();

    if (!d.hasErrors()) {
        // A step that moves nothing is almost certainly a mistake in the rules.
        for (std::size_t p = 0; p < def.parameters.size(); ++p) {
            if (!def.parameters[p].steppable()) continue;
            const engine::SlotLayout layout{static_cast<std::uint32_t>(def.parameters.size())};
            const bool ownRule = std::any_of(def.rules.begin(), def.rules.end(), [&](const engine::MotionRule& r) { return r.target == p; });
            const bool used =
                std::any_of(def.rules.begin(), def.rules.end(), [&](const engine::MotionRule& r) { return r.expression.dependsOn(layout.step(p)); });
            if (ownRule && !used)
                d.warning(def.parameters[p].where,
                          fmt::format("{} has a step but no rule uses {}_step, so its step moves nothing", def.parameters[p].qualifiedName(),
                                      def.parameters[p].qualifiedName()));
        }
    }
    std::shared_ptr<const engine::RobotModel> model;
    if (!d.hasErrors()) {
        try {
            model = std::make_shared<const engine::RobotModel>(std::move(def));
        } catch (const std::invalid_argument& e) {
            d.error(file->locate(file->root()), e.what());
        }
    }
    d.sortByLocation();
    diagnostics.append(d);
    return model;
}

std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path) {
    Diagnostics d;
    auto model = loadRobotFile(path, d);
    if (!model) throw InputError(std::move(d));
    return model;
}

}  // namespace rubicon::robots
