#include "shadekitArguments.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace shadekit
{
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
  std::cerr << "shadekit " << command << ": " << line << "\n";
  return status;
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

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(value);
}

bool IsHelp(const std::vector<std::string>& args)
{
  for (const auto& a : args)
  {
    if (a == "--help" || a == "-h")
    {
      return true;
    }
  }
  return false;
}
} // namespace shadekit
