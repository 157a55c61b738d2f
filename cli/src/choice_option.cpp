#include "choice_option.hpp"

#include <fmt/format.h>

#include <cctype>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::cli {

const std::vector<std::string>* ChoiceOptions::choicesOf(const CLI::Option* option) const {
    const auto found = choices_.find(option);
    return found == choices_.end() ? nullptr : &found->second;
}

CLI::Validator ChoiceOptions::choiceValidator(std::vector<std::string> names) {
    // No description: CLI11 would append it to the type name in help.
    return CLI::Validator(
        [names](std::string& value) -> std::string {
            std::string lowered = value;
            for (char& c : lowered) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            for (const std::string& name : names)
                if (name == lowered) {
                    value = lowered;
                    return {};
                }
            return fmt::format("'{}' is not one of its choices; {}", printable(value), text::suggestion(lowered, names));
        },
        "", "choice");
}

std::string ChoiceOptions::typeName(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& name : names) joined += (joined.empty() ? "" : ",") + name;
    return "{" + joined + "}";
}

CLI::Option* addOffFlag(CLI::App* command, const std::string& name, bool& target, const std::string& help) {
    return command->add_flag_callback(
        name, [&target] { target = false; }, help);
}

}  // namespace rubicon::cli
