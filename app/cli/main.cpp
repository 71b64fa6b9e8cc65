// fur: the headless command-line tool over fur_core. Options and help text
// have one definition each, in CLI11 (one add*Command per subcommand).

#include "commands.hpp"

#include <fur/base/error.hpp>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    CLI::App fur("fur - shell fur rendering from the command line", "fur");
    fur.footer("`fur COMMAND --help` describes each command. With no command, `fur` renders the Leopard\n"
               "preset on the rounded box with the original demo's camera to fur.png (as `fur render`).");
    fur.require_subcommand(1, 1);
    const std::vector<furcli::Command> commands = {
        furcli::addRenderCommand(fur), furcli::addCheckCommand(fur), furcli::addValidateCommand(fur),
        furcli::addExportCommand(fur), furcli::addInfoCommand(fur),  furcli::addTextureCommand(fur),
        furcli::addDiffCommand(fur),   furcli::addBenchCommand(fur),
    };

    std::vector<std::string> args(argv + 1, argv + argc);
    // `fur` and `fur --size 640x360 ...` mean `fur render ...`.
    if (args.empty() || (args[0].rfind('-', 0) == 0 && args[0] != "--help" && args[0] != "-h"))
        args.insert(args.begin(), "render");
    const std::string name = args.empty() ? "" : args[0];
    const auto named = [&](const CLI::App* a) { return a->get_name() == name; };
    if (name.rfind('-', 0) != 0 && fur.get_subcommands(named).empty()) {
        std::cerr << "fur: unknown command '" << name << "'\n\n" << fur.help();
        return 2;
    }
    std::vector<char*> pointers{argv[0]};
    for (std::string& a : args)
        pointers.push_back(a.data());

    try {
        fur.parse(int(pointers.size()), pointers.data());
    } catch (const CLI::CallForHelp& e) {
        return fur.exit(e); // the help of the subcommand that was asked, exit code 0
    } catch (const CLI::CallForAllHelp& e) {
        return fur.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "fur " << name << ": " << e.what() << "\n(see `fur " << name << " --help`)\n";
        return 2;
    }
    for (const furcli::Command& command : commands) {
        if (!command.app->parsed())
            continue;
        try {
            return command.run();
        } catch (const furcli::UsageError& e) {
            std::cerr << "fur " << name << ": " << e.what() << "\n(see `fur " << name << " --help`)\n";
            return 2;
        } catch (const fur::Error& e) {
            std::cerr << "fur " << name << ": " << e.what() << "\n";
            return 1;
        } catch (const std::exception& e) {
            std::cerr << "fur " << name << ": unexpected error: " << e.what() << "\n";
            return 1;
        }
    }
    return 2; // require_subcommand makes this unreachable
}
