#pragma once
// One function per `fur` subcommand; each returns the process exit code and
// throws UsageError or fur::Error for main() to report.

#include "arguments.hpp"

namespace furcli {

int renderCommand(Arguments& args);
int validateCommand(Arguments& args);
int exportCommand(Arguments& args);
int infoCommand(Arguments& args);
int textureCommand(Arguments& args);
int diffCommand(Arguments& args);
int benchCommand(Arguments& args);

extern const char* const kRenderHelp;
extern const char* const kValidateHelp;
extern const char* const kExportHelp;
extern const char* const kInfoHelp;
extern const char* const kTextureHelp;
extern const char* const kDiffHelp;
extern const char* const kBenchHelp;

} // namespace furcli
