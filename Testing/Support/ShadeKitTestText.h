// Test helper: GLSL (or C++) source without its // comments, so that a test of what code a
// shader contains is not fooled by a comment that names a feature.
#ifndef ShadeKitTestText_h
#define ShadeKitTestText_h

#include <string>

inline std::string ShadeKitWithoutComments(const std::string& text)
{
  std::string code;
  for (size_t start = 0; start < text.size();)
  {
    size_t end = text.find('\n', start);
    end = end == std::string::npos ? text.size() : end;
    const std::string line = text.substr(start, end - start);
    code += line.substr(0, line.find("//")) + "\n";
    start = end + 1;
  }
  return code;
}

#endif
