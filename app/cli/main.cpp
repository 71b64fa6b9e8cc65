// fur: the headless command-line tool over fur_core.

#include "commands.hpp"

#include <fur/base/error.hpp>

#include <cstring>
#include <iostream>
#include <string>

namespace {

const char* const kHelp = R"(fur - shell fur rendering from the command line

usage: fur COMMAND [OPTIONS]

commands:
  render     render a preset on a mesh to a PNG (the default command)
  validate   check preset files
  export     write a preset as a portable bundle (JSON + textures)
  info       describe a mesh (glTF or built-in shape)
  texture    write a procedural texture
  diff       compare two images (RMSE, PSNR, SSIM)
  bench      run time against error for the built-in presets

`fur COMMAND --help` describes each command. With no command, `fur` renders
the Leopard preset on the rounded box with the original demo's camera to fur.png.
)";

struct Command {
    const char* name;
    int (*run)(furcli::Arguments&);
    const char* const* help;
};

const Command kCommands[] = {
    {"render", furcli::renderCommand, &furcli::kRenderHelp},
    {"validate", furcli::validateCommand, &furcli::kValidateHelp},
    {"export", furcli::exportCommand, &furcli::kExportHelp},
    {"info", furcli::infoCommand, &furcli::kInfoHelp},
    {"texture", furcli::textureCommand, &furcli::kTextureHelp},
    {"diff", furcli::diffCommand, &furcli::kDiffHelp},
    {"bench", furcli::benchCommand, &furcli::kBenchHelp},
};

} // namespace

int main(int argc, char** argv)
{
    const Command* command = &kCommands[0];
    int first = 1;
    if (argc > 1 && argv[1][0] != '-') {
        command = nullptr;
        for (const Command& c : kCommands)
            if (std::strcmp(argv[1], c.name) == 0)
                command = &c;
        if (!command) {
            std::cerr << "fur: unknown command '" << argv[1] << "'\n\n" << kHelp;
            return 2;
        }
        first = 2;
    } else if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::cout << kHelp;
        return 0;
    }
    try {
        furcli::Arguments args(argc, argv, first);
        if (args.flag("--help") || args.flag("-h")) {
            std::cout << *command->help;
            return 0;
        }
        return command->run(args);
    } catch (const furcli::UsageError& e) {
        std::cerr << "fur " << command->name << ": " << e.what() << "\n(see `fur " << command->name
                  << " --help`)\n";
        return 2;
    } catch (const fur::Error& e) {
        std::cerr << "fur " << command->name << ": " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "fur " << command->name << ": unexpected error: " << e.what() << "\n";
        return 1;
    }
}
