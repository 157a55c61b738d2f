#include "completion.hpp"

#include <fmt/format.h>

#include "usage_errors.hpp"

namespace rubicon::cli {

namespace {

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
    return text;
}

std::vector<std::string> namesOf(const CLI::Option& option) {
    std::vector<std::string> names;
    for (const std::string& name : option.get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option.get_snames()) names.push_back("-" + name);
    return names;
}

// The `case "$prev"` arms for the options of `command` that take a value, and the words it may
// complete to.
std::string valueArms(const CLI::App& command, const ChoiceOptions& choices, const std::string& indent) {
    std::string arms;
    std::vector<std::string> fileOptions;
    for (const CLI::Option* option : command.get_options()) {
        if (!option->nonpositional() || option->get_type_size() == 0) continue;
        const std::vector<std::string> names = namesOf(*option);
        std::string pattern;
        for (const std::string& name : names) pattern += (pattern.empty() ? "" : "|") + name;
        if (const std::vector<std::string>* words = choices.choicesOf(option))
            arms += fmt::format("{}{}) COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); return ;;\n", indent, pattern, joined(*words));
        else
            for (const std::string& name : names) fileOptions.push_back(name);
    }
    if (!fileOptions.empty()) {
        std::string pattern;
        for (const std::string& name : fileOptions) pattern += (pattern.empty() ? "" : "|") + name;
        arms += fmt::format("{}{}) _rubicon_files; return ;;\n", indent, pattern);
    }
    return arms;
}

}  // namespace

std::string bashCompletion(const CLI::App& app, const ChoiceOptions& choices,
                           const std::map<std::string, std::vector<std::string>>& positionalWords) {
    const std::vector<std::string> globals = optionNames(app);
    std::string commands;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
        std::vector<std::string> options = optionNames(*command);
        for (const std::string& global : globals) options.push_back(global);
        const auto words = positionalWords.find(command->get_name());
        const std::string positional = words == positionalWords.end()
            ? std::string("_rubicon_files")
            : fmt::format("COMPREPLY=($(compgen -W \"{}\" -- \"$cur\"))", joined(words->second));
        commands += fmt::format(
            "        {})\n"
            "            case $prev in\n"
            "{}"
            "            esac\n"
            "            if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); else {}; fi\n"
            "            ;;\n",
            command->get_name(), valueArms(*command, choices, "                "), joined(options), positional);
    }
    return fmt::format(
        "# bash completion for rubicon, made by `rubicon completion bash` (docs/cli.md, \"Shell completion\").\n"
        "# Install it as share/bash-completion/completions/rubicon, or source it from ~/.bashrc:\n"
        "#   source <(rubicon completion bash)\n"
        "_rubicon_files() {{\n"
        "    compopt -o filenames 2>/dev/null\n"
        "    mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")  # one a line: names may hold spaces\n"
        "}}\n"
        "_rubicon() {{\n"
        "    local cur=${{COMP_WORDS[COMP_CWORD]}} prev= command= i\n"
        "    ((COMP_CWORD > 0)) && prev=${{COMP_WORDS[COMP_CWORD - 1]}}\n"
        "    COMPREPLY=()\n"
        "    # The command is the first word that is not an option: rubicon's own options take no value.\n"
        "    for ((i = 1; i < COMP_CWORD; i++)); do\n"
        "        if [[ ${{COMP_WORDS[i]}} != -* ]]; then command=${{COMP_WORDS[i]}}; break; fi\n"
        "    done\n"
        "    case $command in\n"
        "        '')\n"
        "            if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); else COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); fi\n"
        "            ;;\n"
        "{}"
        "    esac\n"
        "}}\n"
        "complete -F _rubicon rubicon\n",
        joined(globals), joined(commandNames(app)), commands);
}

}  // namespace rubicon::cli
