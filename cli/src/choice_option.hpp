#pragma once
// Options whose value is one of a few names (--camera overview|operator|follow), and the flags
// that switch something off (--no-grid). The packaged CLI11 (2.1.2) prints a CheckedTransformer's
// map of enums as "ENUM:value in {follow->,operator->,overview-> } OR {,, }" and a "!--no-grid"
// flag as "--no-grid{false}"; these print "--camera {overview,operator,follow}=overview" and
// "--no-grid". The names are kept, per option, for the shell completion (completion.hpp).

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rubicon::cli {

class ChoiceOptions {
public:
    // Adds `name` to `command`: one of `choices` (any case), which sets `variable`; `defaultName`
    // is shown in help as the default (the variable keeps its value when the option is not given).
    template <class Value>
    CLI::Option* add(CLI::App* command, const std::string& name, Value& variable, std::vector<std::pair<std::string, Value>> choices,
                     const std::string& help, const std::string& defaultName) {
        std::vector<std::string> names;
        for (const auto& choice : choices) names.push_back(choice.first);
        CLI::Option* option = command->add_option_function<std::string>(
            name,
            [&variable, choices](const std::string& chosen) {
                for (const auto& choice : choices)
                    if (choice.first == chosen) variable = choice.second;
            },
            help);
        option->transform(choiceValidator(names))->type_name(typeName(names))->default_str(defaultName);
        choices_[option] = std::move(names);
        return option;
    }

    // The names an option takes, or none if it is not one of these.
    const std::vector<std::string>* choicesOf(const CLI::Option* option) const;

private:
    // Lowers the value's case, and refuses a name not among `names` with the list and the nearest.
    static CLI::Validator choiceValidator(std::vector<std::string> names);
    static std::string typeName(const std::vector<std::string>& names);
    std::map<const CLI::Option*, std::vector<std::string>> choices_;
};

// A flag that sets `target` to false when given ("--no-grid"), shown in help as the flag alone.
CLI::Option* addOffFlag(CLI::App* command, const std::string& name, bool& target, const std::string& help);

}  // namespace rubicon::cli
