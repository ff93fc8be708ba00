// Small argument helpers shared by the `shadekit` subcommands.
#ifndef shadekitArguments_h
#define shadekitArguments_h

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

// "WxH" with both in 1..16384; false on anything else.
bool ParseSize(const std::string& text, int& width, int& height);

// A number with nothing after it; false otherwise.
bool ParseNumber(const std::string& text, double& value);

bool IsHelp(const std::vector<std::string>& args);
} // namespace shadekit

int shadekitRender(const std::vector<std::string>& args);
int shadekitCompare(const std::vector<std::string>& args);
int shadekitInfo(const std::vector<std::string>& args);
int shadekitBench(const std::vector<std::string>& args);

#endif
