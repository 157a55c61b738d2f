#include "usage_errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "console.hpp"
#include "exit_codes.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::cli {

namespace {

std::string listed(const std::vector<std::string>& names) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return list;
}

bool looksLikeOption(const std::string& word) {
    if (word.size() < 2 || word[0] != '-') return false;
    // A negative number is a value, not an option.
    return !(std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.');
}

// The first word that is not an option: global options take no value, so it is the command.
std::string commandWord(const std::vector<std::string>& arguments) {
    for (const std::string& word : arguments) {
        if (word == "--") return {};
        if (!word.empty() && word[0] != '-') return word;
    }
    return {};
}

}  // namespace

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(command->get_name());
    return names;
}

std::vector<std::string> optionNames(const CLI::App& command) {
    std::vector<std::string> names;
    for (const CLI::Option* option : command.get_options()) {
        for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
        for (const std::string& name : option->get_snames()) names.push_back("-" + name);
    }
    return names;
}

std::string unknownCommandMessage(const CLI::App& app, const std::string& word) {
    const std::vector<std::string> names = commandNames(app);
    if (const auto nearest = text::closestMatch(word, names))
        return fmt::format("unknown command '{}'; did you mean '{}'?", printable(word), *nearest);
    return fmt::format("unknown command '{}'; the commands are {}", printable(word), listed(names));
}

int reportUsageError(CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& arguments) {
    if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
        app.exit(error);  // --help, --version: printed on standard output
        return kExitOk;
    }
    const std::string word = commandWord(arguments);
    CLI::App* command = nullptr;
    if (!word.empty()) {
        try {
            command = app.get_subcommand(word);
        } catch (const CLI::OptionNotFound&) {
            complain("rubicon: {}\nrun 'rubicon help' for the list\n", unknownCommandMessage(app, word));
            return kExitBadInput;
        }
    }
    const std::string who = command ? "rubicon " + command->get_name() : std::string("rubicon");
    const std::string seeAlso = command ? fmt::format("run 'rubicon help {}' for its options", command->get_name()) : "run 'rubicon help'";

    // What CLI11 left over, from the program and from the command: an unknown option there is
    // the mistake to report, whatever CLI11 found wrong first (without a command, that one is
    // missing).
    std::vector<std::string> left = app.remaining(true);
    if (command)
        for (const std::string& extra : command->remaining()) left.push_back(extra);
    std::vector<std::string> known = optionNames(app);
    if (command)
        for (const std::string& name : optionNames(*command)) known.push_back(name);
    for (const std::string& extra : left) {
        if (!looksLikeOption(extra)) continue;
        const std::string name = extra.substr(0, extra.find('='));
        if (std::find(known.begin(), known.end(), name) != known.end()) continue;
        std::vector<std::string> candidates = command ? optionNames(*command) : std::vector<std::string>{};
        for (const std::string& global : optionNames(app))
            if (std::find(candidates.begin(), candidates.end(), global) == candidates.end()) candidates.push_back(global);
        if (const auto nearest = text::closestMatch(name, candidates))
            complain("{}: unknown option '{}'; did you mean '{}'?\n{}\n", who, printable(name), *nearest, seeAlso);
        else complain("{}: unknown option '{}'\n{}\n", who, printable(name), seeAlso);
        return kExitBadInput;
    }
    if (!command) {
        complain("rubicon: no command given; the commands are {}\nrun 'rubicon help' for what each does, 'rubicon help COMMAND' for its options\n",
                 listed(commandNames(app)));
        return kExitBadInput;
    }
    if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
        std::string words;
        for (const std::string& extra : left) words += (words.empty() ? "'" : ", '") + printable(extra) + "'";
        complain("{}: unexpected argument{} {}\n{}\n", who, left.size() == 1 ? "" : "s", words, seeAlso);
        return kExitBadInput;
    }
    complain("{}: {}\n{}\n", who, printable(error.what()), seeAlso);
    return kExitBadInput;
}

}  // namespace rubicon::cli
