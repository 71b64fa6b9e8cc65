#pragma once
// One function per `fur` subcommand: each adds its CLI11 definition to `fur`
// and returns what runs it. A run returns the exit code and throws
// UsageError or fur::Error for main() to report.

#include "cli_options.hpp"

namespace furcli {

Command addRenderCommand(CLI::App& fur);
Command addCheckCommand(CLI::App& fur);
Command addValidateCommand(CLI::App& fur);
Command addExportCommand(CLI::App& fur);
Command addInfoCommand(CLI::App& fur);
Command addTextureCommand(CLI::App& fur);
Command addDiffCommand(CLI::App& fur);
Command addBenchCommand(CLI::App& fur);

} // namespace furcli
