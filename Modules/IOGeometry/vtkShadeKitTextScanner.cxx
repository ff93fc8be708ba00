#include "vtkShadeKitTextScanner.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace
{
bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Shown in messages: at most 32 characters of the word, non-printable bytes as '?'.
std::string Quote(std::string_view word)
{
  std::string out = "'";
  for (size_t i = 0; i < word.size() && i < 32; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(word[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  return out + (word.size() > 32 ? "...'" : "'");
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitTextScanner::vtkShadeKitTextScanner(const char* begin, const char* end)
  : Position(begin)
  , End(end)
{
}

//------------------------------------------------------------------------------
void vtkShadeKitTextScanner::SkipBlanks()
{
  while (this->Position < this->End && IsBlank(*this->Position))
  {
    ++this->Position;
  }
  if (this->Comment && this->Position < this->End && *this->Position == this->Comment)
  {
    while (this->Position < this->End && *this->Position != '\n')
    {
      ++this->Position;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitTextScanner::AtLineEnd()
{
  this->SkipBlanks();
  return this->Position >= this->End || *this->Position == '\n';
}

//------------------------------------------------------------------------------
bool vtkShadeKitTextScanner::NextLine()
{
  while (this->Position < this->End && *this->Position != '\n')
  {
    ++this->Position;
  }
  if (this->Position >= this->End)
  {
    return false;
  }
  ++this->Position;
  ++this->Line;
  return this->Position < this->End;
}

//------------------------------------------------------------------------------
bool vtkShadeKitTextScanner::Word(std::string_view& word)
{
  this->SkipBlanks();
  const char* start = this->Position;
  while (this->Position < this->End && *this->Position != '\n' && !IsBlank(*this->Position) &&
         !(this->Comment && *this->Position == this->Comment))
  {
    ++this->Position;
  }
  word = std::string_view(start, static_cast<size_t>(this->Position - start));
  if (!word.empty())
  {
    this->LastWordLine = this->Line;
  }
  return !word.empty();
}

//------------------------------------------------------------------------------
std::string_view vtkShadeKitTextScanner::RestOfLine()
{
  this->SkipBlanks();
  const char* start = this->Position;
  while (this->Position < this->End && *this->Position != '\n')
  {
    ++this->Position;
  }
  const char* stop = this->Position;
  while (stop > start && IsBlank(stop[-1]))
  {
    --stop;
  }
  return std::string_view(start, static_cast<size_t>(stop - start));
}

//------------------------------------------------------------------------------
bool vtkShadeKitTextScanner::Token(std::string_view& word)
{
  while (true)
  {
    if (this->Word(word))
    {
      return true;
    }
    if (this->Position >= this->End)
    {
      return false;
    }
    ++this->Position; // the '\n'
    ++this->Line;
  }
}

//------------------------------------------------------------------------------
vtkShadeKitTextScanner::NumberStatus vtkShadeKitTextScanner::ParseDouble(std::string_view word, double& value)
{
  if (word.empty())
  {
    return NumberStatus::Missing;
  }
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (*first == '+' && word.size() > 1 && first[1] != '-')
  {
    ++first; // from_chars takes no '+'
  }
  double parsed = 0;
  const auto result = std::from_chars(first, last, parsed, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range && result.ptr == last)
  {
    // Too small to represent is zero (1e-400); too large is an error (1e400).
    const std::string_view digits(first, static_cast<size_t>(last - first));
    const size_t e = digits.find_first_of("eE");
    if (e != std::string_view::npos && e + 1 < digits.size() && digits[e + 1] == '-')
    {
      value = 0;
      return NumberStatus::Ok;
    }
    return NumberStatus::OutOfRange;
  }
  if (result.ec != std::errc() || result.ptr != last)
  {
    return NumberStatus::NotANumber;
  }
  if (!std::isfinite(parsed))
  {
    return NumberStatus::NotFinite;
  }
  value = parsed;
  return NumberStatus::Ok;
}

//------------------------------------------------------------------------------
vtkShadeKitTextScanner::NumberStatus vtkShadeKitTextScanner::ParseInteger(std::string_view word, long long& value)
{
  if (word.empty())
  {
    return NumberStatus::Missing;
  }
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (*first == '+' && word.size() > 1 && first[1] != '-')
  {
    ++first;
  }
  long long parsed = 0;
  const auto result = std::from_chars(first, last, parsed, 10);
  if (result.ec == std::errc::result_out_of_range && result.ptr == last)
  {
    return NumberStatus::OutOfRange;
  }
  if (result.ec != std::errc() || result.ptr != last)
  {
    return NumberStatus::NotANumber;
  }
  value = parsed;
  return NumberStatus::Ok;
}

//------------------------------------------------------------------------------
std::string vtkShadeKitTextScanner::FormatNumber(double value)
{
  if (std::isfinite(value) && std::fabs(value) < 1e15 && value == std::floor(value))
  {
    return std::to_string(static_cast<long long>(value));
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

//------------------------------------------------------------------------------
std::string vtkShadeKitTextScanner::Describe(NumberStatus status, std::string_view word)
{
  switch (status)
  {
    case NumberStatus::Ok:
      return Quote(word) + " is a number";
    case NumberStatus::Missing:
      return "a number is missing";
    case NumberStatus::NotANumber:
      return Quote(word) + " is not a number";
    case NumberStatus::OutOfRange:
      return Quote(word) + " is out of range";
    case NumberStatus::NotFinite:
      return Quote(word) + " is not a finite number";
  }
  return "bad number";
}
