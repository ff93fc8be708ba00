#include "shadekitArguments.h"

#include "vtkVersion.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace shadekit
{
namespace
{
// CLI11's generated help, laid out as shadekit's always was: the usage line first, then what
// the command does, its arguments and options, and the notes.
class HelpFormatter : public CLI::Formatter
{
public:
  // What follows "usage: shadekit <command>" for each app.
  std::map<const CLI::App*, std::string> Synopses;

  std::string make_usage(const CLI::App* app, std::string name) const override
  {
    const auto synopsis = this->Synopses.find(app);
    return "usage: " + name + (synopsis == this->Synopses.end() ? "" : " " + synopsis->second) + "\n";
  }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override
  {
    std::ostringstream out;
    out << this->make_usage(app, name) << this->make_description(app) << this->make_positionals(app)
        << this->make_groups(app, mode) << this->make_subcommands(app, mode);
    const std::string footer = this->make_footer(app);
    if (!footer.empty())
    {
      out << "\n" << footer;
    }
    return out.str();
  }
};

const char* const HelpDescription = "print this help and exit";

HelpFormatter& Formatter(const CLI::App& shadekit)
{
  return *std::static_pointer_cast<HelpFormatter>(shadekit.get_formatter());
}

// The subcommand being parsed, or nullptr.
const CLI::App* Parsed(const CLI::App& shadekit)
{
  const auto parsed = shadekit.get_subcommands();
  return parsed.empty() ? nullptr : parsed.front();
}
} // namespace

int Fail(const std::string& command, const std::string& message, int status)
{
  // One line, whatever the message holds (EGL's attempts, a reader's multi-line text).
  std::string line;
  for (size_t i = 0; i < message.size(); ++i)
  {
    const char c = message[i];
    if (c == '\n' || c == '\r')
    {
      while (!line.empty() && (line.back() == ' ' || line.back() == ':'))
      {
        line.pop_back();
      }
      if (!line.empty() && i + 1 < message.size())
      {
        line += "; ";
      }
      while (i + 1 < message.size() && (message[i + 1] == ' ' || message[i + 1] == '\n'))
      {
        ++i;
      }
      continue;
    }
    line += c == '\t' ? ' ' : c;
  }
  std::cerr << "shadekit" << (command.empty() ? "" : " " + command) << ": " << line << "\n";
  return status;
}

void SetUpShadeKit(CLI::App& shadekit)
{
  auto formatter = std::make_shared<HelpFormatter>();
  formatter->Synopses[&shadekit] = "<command> [options]";
  formatter->label("Positionals", "arguments");
  shadekit.formatter(formatter);
  shadekit.name("shadekit");
  shadekit.description("render scene files, compare images, report the rendering setup");
  shadekit.footer("shadekit <command> --help: the options of one command\n"
                  "exit status: 0 success, 1 compare over threshold, 2 bad usage or input, 3 no OpenGL context");
  // Every option, the subcommands' included: listed under "options", the last of several wins.
  shadekit.option_defaults()->group("options")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  shadekit.set_help_flag("-h,--help", HelpDescription);
  shadekit.set_version_flag("--version",
                            std::string("shadekit ") + SHADEKIT_VERSION + " (VTK " + vtkVersion::GetVTKVersion() + ")",
                            "ShadeKit's and VTK's versions");
  shadekit.add_flag("--verbose", "with any command: also print VTK's own messages");
  // An unknown command is reported by main, with the usage; a second command name is an argument
  // of the first.
  shadekit.allow_extras();
  shadekit.require_subcommand(0, 1);
}

bool Verbose(const CLI::App& shadekit)
{
  const CLI::App* command = Parsed(shadekit);
  return shadekit.count("--verbose") > 0 || (command && command->count("--verbose") > 0);
}

std::string Help(const CLI::App& shadekit)
{
  return shadekit.get_formatter()->make_help(&shadekit, shadekit.get_name(), CLI::AppFormatMode::Normal);
}

CLI::App* AddCommand(CLI::App& shadekit, const std::string& name, const std::string& synopsis,
                     const std::string& summary, const std::string& about)
{
  CLI::App* command = shadekit.add_subcommand(name, summary);
  Formatter(shadekit).Synopses[command] = synopsis.empty() ? "[options]" : synopsis + " [options]";
  command->group("commands");
  command->footer(about);
  command->set_help_flag("-h,--help", HelpDescription); // again: into the "options" group
  command->add_flag("--verbose", "also print VTK's own messages (kept quiet otherwise)");
  return command;
}

CLI::Option* AddValue(CLI::App& command, const std::string& names, const std::string& valueName,
                      const std::function<std::string(const std::string& text)>& parse, const std::string& description)
{
  const auto read = [parse](const std::string& text)
  {
    const std::string problem = parse(text);
    if (!problem.empty())
    {
      throw CLI::ValidationError(problem);
    }
  };
  return command.add_option_function<std::string>(names, read, description)->type_name(valueName);
}

CLI::Option* AddOutput(CLI::App& command, std::string& path, const std::string& valueName,
                       const std::string& description)
{
  return command.add_option("-o,--output,--out", path, description)->type_name(valueName);
}

bool MakeFolder(const std::string& folder, std::string& error)
{
  std::error_code code;
  std::filesystem::create_directories(folder, code);
  if (code)
  {
    error = folder + ": cannot create the folder: " + code.message();
    return false;
  }
  return true;
}

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(value);
}

bool ParseSize(const std::string& text, int& width, int& height)
{
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size())
  {
    return false;
  }
  char* end = nullptr;
  const long w = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + x)
  {
    return false;
  }
  const long h = std::strtol(text.c_str() + x + 1, &end, 10);
  if (*end != '\0' || w < 1 || h < 1 || w > 16384 || h > 16384)
  {
    return false;
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}

std::string UnknownOption(const std::string& command, const std::string& argument)
{
  return "unknown option '" + argument + "' (see shadekit " + command + " --help)";
}

int ParseFailed(const CLI::App& shadekit, const CLI::ParseError& error, const std::vector<std::string>& args)
{
  const std::string kind = error.get_name();
  if (kind == "CallForHelp")
  {
    std::cout << shadekit.help(); // the parsed subcommand's
    return Success;
  }
  if (kind == "CallForVersion")
  {
    std::cout << error.what() << "\n";
    return Success;
  }
  const CLI::App* command = Parsed(shadekit);
  const std::string name = command ? command->get_name() : "";
  const std::string seeHelp = " (see shadekit" + (command ? " " + name : "") + " --help)";
  if (kind == "ValidationError") // ShadeKit's own message (AddValue)
  {
    return Fail(name, error.what());
  }
  // CLI11 stops for a missing value only when the arguments run out: the last one is the
  // option, as it was typed.
  if (kind == "ArgumentMismatch" && !args.empty() && args.back().size() > 1 && args.back()[0] == '-')
  {
    return Fail(name, args.back().substr(0, args.back().find('=')) + " needs a value" + seeHelp);
  }
  return Fail(name, error.what() + seeHelp);
}
} // namespace shadekit
