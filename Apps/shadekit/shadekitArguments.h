// The command line of `shadekit`, on CLI11: the exit statuses, the one-line error, the way every
// subcommand is declared, and the options the subcommands share.
#ifndef shadekitArguments_h
#define shadekitArguments_h

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace shadekit
{
// Exit statuses, the same for every subcommand (README: "The CLI").
enum ExitStatus
{
  Success = 0,
  OverThreshold = 1, // compare: the images differ by more than --threshold
  BadInput = 2,      // bad usage, bad or missing input file
  RenderFailed = 3   // no OpenGL context could be created
};

// Prints "shadekit <command>: message" on stderr, as one line, and returns `status`.
int Fail(const std::string& command, const std::string& message, int status = BadInput);

// A subcommand: the CLI11 app that parses its arguments, and what runs once they are parsed.
struct Command
{
  CLI::App* App = nullptr;
  std::function<int()> Run;
};

// The `shadekit` app: its usage line, --help, --version, --verbose, the generated help's layout,
// and at most one subcommand.
void SetUpShadeKit(CLI::App& shadekit);

// Whether --verbose was given, before the subcommand or after it.
bool Verbose(const CLI::App& shadekit);

// The help of `shadekit` itself, whichever subcommand was parsed.
std::string Help(const CLI::App& shadekit);

// Adds the subcommand `name` with what every one has: --help, --verbose, `synopsis` in its usage
// line ("usage: shadekit <name> <synopsis> [options]"), `summary` in the list of commands, `about`
// under its options; arguments it does not take are left in its remaining(), for it to report.
CLI::App* AddCommand(CLI::App& shadekit, const std::string& name, const std::string& synopsis,
                     const std::string& summary, const std::string& about);

// An option with one value, read by `parse`: it returns "" when `text` is good (having set its
// target), else the whole one-line message ("--size 'abc': expected WxH, ...").
CLI::Option* AddValue(CLI::App& command, const std::string& names, const std::string& valueName,
                      const std::function<std::string(const std::string& text)>& parse, const std::string& description);

// -o, --output, --out: where a command writes (render: the image; bench: the folder).
CLI::Option* AddOutput(CLI::App& command, std::string& path, const std::string& valueName,
                       const std::string& description);

// Makes `folder` and the folders above it that are missing; false (with `error`, naming the
// folder) if it cannot.
bool MakeFolder(const std::string& folder, std::string& error);

// A number with nothing after it; false otherwise (and for NaN or infinity).
bool ParseNumber(const std::string& text, double& value);

// "WxH" with both in 1..16384; false on anything else.
bool ParseSize(const std::string& text, int& width, int& height);

// "unknown option '--fast' (see shadekit render --help)"
std::string UnknownOption(const std::string& command, const std::string& argument);

// What a failed parse prints (the help, the version, or the one-line error) and the exit status.
int ParseFailed(const CLI::App& shadekit, const CLI::ParseError& error, const std::vector<std::string>& args);
} // namespace shadekit

shadekit::Command shadekitRender(CLI::App& shadekit);
shadekit::Command shadekitCompare(CLI::App& shadekit);
shadekit::Command shadekitInfo(CLI::App& shadekit);
shadekit::Command shadekitBench(CLI::App& shadekit);

#endif
