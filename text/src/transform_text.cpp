#include "rubicon/text/transform_text.hpp"

#include <fmt/format.h>

namespace rubicon::text {

using engine::ElementaryTransform;

namespace {

void flattenProduct(const ExprNode& node, std::vector<const ExprNode*>& factors) {
    if (node.kind == ExprNode::Kind::multiply) {
        flattenProduct(node.children[0], factors);
        flattenProduct(node.children[1], factors);
    } else {
        factors.push_back(&node);
    }
}

}  // namespace

NameResolver constantsOnly() {
    return [](const ExprNode& name, Diagnostics& d) -> std::optional<NameBinding> {
        d.error(name.where, fmt::format("'{}' cannot be used here; this transform must be constant", name.name));
        return std::nullopt;
    };
}

const NamedConstant* findConstant(const Constants& constants, std::string_view name) {
    for (const NamedConstant& c : constants)
        if (c.name == name) return &c;
    return nullptr;
}

NameResolver constantResolver(const Constants& constants) {
    return [&constants](const ExprNode& name, Diagnostics& d) -> std::optional<NameBinding> {
        if (const NamedConstant* c = findConstant(constants, name.name)) return NameBinding::constantValue(c->value, c->dimension);
        if (constants.empty()) {
            d.error(name.where, fmt::format("'{}' cannot be used here; this transform must be constant", name.name));
            return std::nullopt;
        }
        std::vector<std::string> names;
        for (const NamedConstant& c : constants) names.push_back(c.name);
        d.error(name.where,
                fmt::format("'{}' cannot be used here: this must be constant, made of numbers and the robot's dimensions; {}", name.name,
                            suggestion(name.name, names)));
        return std::nullopt;
    };
}

std::optional<TransformText> readTransform(const YamlFile& file, const YAML::Node& node, bool allowParent, const NameResolver& resolve,
                                           const units::DefaultUnits& defaults, Diagnostics& diagnostics) {
    if (!node.IsScalar()) {
        diagnostics.error(file.locate(node), "a transform must be written as text, like 'translate(0, 0, 2) * rotate_z(90)'");
        return std::nullopt;
    }
    const std::size_t errorsBefore = diagnostics.errorCount();
    TokenStream tokens(scalarTokens(file, node, diagnostics), diagnostics);
    std::optional<ExprNode> tree = parseExpression(tokens);
    if (!tree) return std::nullopt;
    if (!tokens.at(TokenKind::end)) {
        diagnostics.error(tokens.peek().where, fmt::format("expected '*' or the end of the transform, found {}", quoted(tokens.peek())));
        return std::nullopt;
    }
    std::vector<const ExprNode*> factors;
    flattenProduct(*tree, factors);

    TransformText result;
    for (std::size_t i = 0; i < factors.size(); ++i) {
        const ExprNode& f = *factors[i];
        if (f.kind == ExprNode::Kind::name) {
            if (f.name == "identity") continue;
            if (i == 0 && allowParent) {
                result.parent = f.name;
                result.parentWhere = f.where;
                continue;
            }
            diagnostics.error(f.where,
                              allowParent ? fmt::format("a frame name ('{}') may only come first", f.name)
                                          : fmt::format("expected translate(...), rotate_x/y/z(...) or identity, found '{}'", f.name));
            continue;
        }
        if (f.kind != ExprNode::Kind::call) {
            diagnostics.error(f.where, "expected translate(...), rotate_x(...), rotate_y(...), rotate_z(...) or identity");
            continue;
        }
        ElementaryTransform e;
        std::size_t arity = 1;
        if (f.name == "translate") {
            e.kind = ElementaryTransform::Kind::translate;
            arity = 3;
        } else if (f.name == "rotate_x") {
            e.kind = ElementaryTransform::Kind::rotate_x;
        } else if (f.name == "rotate_y") {
            e.kind = ElementaryTransform::Kind::rotate_y;
        } else if (f.name == "rotate_z") {
            e.kind = ElementaryTransform::Kind::rotate_z;
        } else {
            diagnostics.error(
                f.where,
                fmt::format("unknown transform '{}'; {}", f.name, suggestion(f.name, {"translate", "rotate_x", "rotate_y", "rotate_z", "identity"})));
            continue;
        }
        if (f.children.size() != arity) {
            diagnostics.error(f.where, fmt::format("{} takes {} argument{}, not {}", f.name, arity, arity == 1 ? "" : "s", f.children.size()));
            continue;
        }
        const units::Dimension wanted = arity == 3 ? units::length : units::angle;
        for (std::size_t a = 0; a < arity; ++a) {
            std::optional<CompiledExpression> arg = compileExpression(f.children[a], resolve, defaults, wanted, diagnostics);
            if (arg) e.arguments[a] = std::move(arg->expression);
        }
        result.chain.push_back(std::move(e));
    }
    if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
    return result;
}

engine::Pose evaluateConstantChain(const std::vector<ElementaryTransform>& chain) {
    engine::Pose pose = engine::Pose::Identity();
    for (const ElementaryTransform& e : chain) {
        const double a = e.arguments[0].evaluate({});
        switch (e.kind) {
            case ElementaryTransform::Kind::translate:
                pose.translate(Eigen::Vector3d(a, e.arguments[1].evaluate({}), e.arguments[2].evaluate({})));
                break;
            case ElementaryTransform::Kind::rotate_x: pose.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX())); break;
            case ElementaryTransform::Kind::rotate_y: pose.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY())); break;
            case ElementaryTransform::Kind::rotate_z: pose.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); break;
        }
    }
    return pose;
}

std::optional<engine::Pose> readConstantPose(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults,
                                             Diagnostics& diagnostics, const Constants* constants) {
    std::optional<TransformText> t =
        readTransform(file, node, false, constants ? constantResolver(*constants) : constantsOnly(), defaults, diagnostics);
    if (!t) return std::nullopt;
    engine::Pose pose = evaluateConstantChain(t->chain);
    if (const double far = pose.translation().norm(); far > kMaxLength) {
        diagnostics.error(file.locate(node),
                          fmt::format("this pose is {:g} m from the origin; rubicon takes positions of at most {:g} km "
                                      "from it",
                                      far, kMaxLength / 1000));
        return std::nullopt;
    }
    return pose;
}

}  // namespace rubicon::text
