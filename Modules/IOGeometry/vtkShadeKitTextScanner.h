/**
 * @class vtkShadeKitTextScanner
 * @brief Strict, bounded reading of numbers and words from the text of a mesh file.
 *
 * The text mesh readers (OBJ, OFF, PLY and STL in ASCII) read through this class: it never
 * reads past the end it is given, keeps the line number for messages, parses numbers with
 * std::from_chars (no locale, no NUL terminator needed), and tells a number that is not one
 * ("abc"), one out of range ("1e400") and one that is not finite ("nan") apart, so that each
 * reader can name the problem.
 */
#ifndef vtkShadeKitTextScanner_h
#define vtkShadeKitTextScanner_h

#include "ShadeKitIOGeometryModule.h" // for the export macro

#include <cstddef>     // for size_t
#include <string>      // for messages
#include <string_view> // for words

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitTextScanner
{
public:
  vtkShadeKitTextScanner(const char* begin, const char* end);

  /** Comments start with this character and run to the end of the line ('\0': none). */
  void SetCommentCharacter(char c) { this->Comment = c; }

  bool AtEnd() const { return this->Position >= this->End; }
  /** 1-based line of the next character to be read. */
  size_t GetLine() const { return this->Line; }
  size_t GetRemainingBytes() const { return static_cast<size_t>(this->End - this->Position); }
  const char* GetPosition() const { return this->Position; }

  // --- Line-oriented reading (OBJ, PLY headers): words never cross a line end ---
  /** Skips spaces, tabs and '\r' (and a comment) on the current line. */
  void SkipBlanks();
  /** True when only blanks (or a comment) remain on the current line. */
  bool AtLineEnd();
  /** Moves to the start of the next line; false at the end of the text. */
  bool NextLine();
  /** The next word on the current line; false (and empty) when the line has no more. */
  bool Word(std::string_view& word);
  /** The rest of the current line, trimmed (the line end itself is not consumed). */
  std::string_view RestOfLine();

  // --- Token-oriented reading (OFF, ASCII PLY bodies, ASCII STL): words across lines ---
  /** The next word, skipping blank lines and comments; false at the end of the text. */
  bool Token(std::string_view& word);
  /** The line of the last word Token() or Word() returned (where a truncated file ends). */
  size_t GetLastWordLine() const { return this->LastWordLine; }

  enum class NumberStatus
  {
    Ok,
    Missing,    // no word left (on the line, or in the text)
    NotANumber, // a word that is not a number
    OutOfRange, // too large or too small for a double (1e400)
    NotFinite   // nan, inf
  };
  /** Parses `word` as a whole double ("+1.5" allowed). */
  static NumberStatus ParseDouble(std::string_view word, double& value);
  /** Parses `word` as a whole integer (no sign allowed when `unsignedOnly`). */
  static NumberStatus ParseInteger(std::string_view word, long long& value);
  /** A value read from a file, for a message: "12" for whole numbers, "3.3e+118" otherwise
   *  (converting such a double to an integer type would be undefined). */
  static std::string FormatNumber(double value);
  /** Words of a problem: "'abc' is not a number", "'1e400' is out of range"... */
  static std::string Describe(NumberStatus status, std::string_view word);

private:
  const char* Position;
  const char* End;
  size_t Line = 1;
  size_t LastWordLine = 1;
  char Comment = '\0';
};

#endif
