// Test helper: the code of a GLSL source that its preprocessor keeps, for tests of what a
// shader variant contains. It evaluates the source's own object-like `#define`s of integers and
// its `#if`, `#ifdef`, `#ifndef`, `#elif`, `#else` and `#endif` (with defined(), !, &&, ||,
// comparisons and parentheses, as the GLSL preprocessor does), expands its one-parameter
// function-like macros, drops the directives and the comments, and keeps every other line of the
// branches taken.
#ifndef ShadeKitGLSLActiveCode_h
#define ShadeKitGLSLActiveCode_h

#include "ShadeKitTestText.h"

#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ShadeKitGLSL
{
class Expression
{
public:
  Expression(const std::string& text, const std::map<std::string, long>& macros)
    : Text(text)
    , Macros(macros)
  {
  }
  long Evaluate()
  {
    const long value = this->Or();
    this->Skip();
    if (this->At != this->Text.size())
    {
      throw std::runtime_error("cannot evaluate #if " + this->Text);
    }
    return value;
  }

private:
  void Skip()
  {
    while (this->At < this->Text.size() && std::isspace(static_cast<unsigned char>(this->Text[this->At])))
    {
      ++this->At;
    }
  }
  bool Eat(const std::string& op)
  {
    this->Skip();
    if (this->Text.compare(this->At, op.size(), op) == 0)
    {
      this->At += op.size();
      return true;
    }
    return false;
  }
  std::string Name()
  {
    this->Skip();
    const size_t start = this->At;
    while (this->At < this->Text.size() &&
           (std::isalnum(static_cast<unsigned char>(this->Text[this->At])) || this->Text[this->At] == '_'))
    {
      ++this->At;
    }
    return this->Text.substr(start, this->At - start);
  }
  long Primary()
  {
    if (this->Eat("("))
    {
      const long value = this->Or();
      if (!this->Eat(")"))
      {
        throw std::runtime_error("unbalanced parentheses in #if " + this->Text);
      }
      return value;
    }
    if (this->Eat("!"))
    {
      return !this->Primary();
    }
    const std::string name = this->Name();
    if (name.empty())
    {
      throw std::runtime_error("cannot evaluate #if " + this->Text);
    }
    if (std::isdigit(static_cast<unsigned char>(name[0])))
    {
      return std::stol(name);
    }
    if (name == "defined")
    {
      const bool parenthesised = this->Eat("(");
      const std::string macro = this->Name();
      if (parenthesised && !this->Eat(")"))
      {
        throw std::runtime_error("unbalanced parentheses in #if " + this->Text);
      }
      return this->Macros.count(macro);
    }
    const auto it = this->Macros.find(name);
    return it == this->Macros.end() ? 0 : it->second;
  }
  long Comparison()
  {
    const long left = this->Primary();
    for (const char* op : { "==", "!=", "<=", ">=", "<", ">" })
    {
      if (this->Eat(op))
      {
        const long right = this->Primary();
        const std::string o = op;
        return o == "==" ? left == right
          : o == "!="    ? left != right
          : o == "<="    ? left <= right
          : o == ">="    ? left >= right
          : o == "<"     ? left < right
                         : left > right;
      }
    }
    return left;
  }
  long And()
  {
    long value = this->Comparison();
    while (this->Eat("&&"))
    {
      const long right = this->Comparison();
      value = value && right;
    }
    return value;
  }
  long Or()
  {
    long value = this->And();
    while (this->Eat("||"))
    {
      const long right = this->And();
      value = value || right;
    }
    return value;
  }

  const std::string& Text;
  const std::map<std::string, long>& Macros;
  size_t At = 0;
};

struct FunctionMacro
{
  std::string Parameter, Body;
};

// `line` with every call of a function-like macro replaced by its body (one level, as the chunks
// use them).
inline std::string Expand(std::string line, const std::map<std::string, FunctionMacro>& functions)
{
  for (const auto& [name, macro] : functions)
  {
    for (size_t at = line.find(name + "("); at != std::string::npos; at = line.find(name + "(", at))
    {
      size_t end = at + name.size() + 1;
      for (int depth = 1; end < line.size() && depth > 0; ++end)
      {
        depth += line[end] == '(' ? 1 : line[end] == ')' ? -1 : 0;
      }
      const std::string argument = line.substr(at + name.size() + 1, end - at - name.size() - 2);
      std::string body = macro.Body;
      for (size_t p = body.find(macro.Parameter); p != std::string::npos; p = body.find(macro.Parameter, p))
      {
        body.replace(p, macro.Parameter.size(), argument);
        p += argument.size();
      }
      line.replace(at, end - at, body);
      at += body.size();
    }
  }
  return line;
}
} // namespace ShadeKitGLSL

inline std::string ShadeKitGLSLActiveCode(const std::string& source)
{
  std::map<std::string, long> macros;
  std::map<std::string, ShadeKitGLSL::FunctionMacro> functions;
  struct Branch
  {
    bool Outer;  // the enclosing region is kept
    bool Taken;  // some branch of this #if has been kept
    bool Active; // the current branch is kept
  };
  std::vector<Branch> branches;
  const auto active = [&] { return branches.empty() || branches.back().Active; };
  std::istringstream in(ShadeKitWithoutComments(source));
  std::string code;
  for (std::string line; std::getline(in, line);)
  {
    const size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#')
    {
      code += active() ? ShadeKitGLSL::Expand(line, functions) + "\n" : "";
      continue;
    }
    std::istringstream directive(line.substr(hash + 1));
    std::string word, rest;
    directive >> word;
    std::getline(directive, rest);
    const auto evaluate = [&] { return ShadeKitGLSL::Expression(rest, macros).Evaluate() != 0; };
    if (word == "if" || word == "ifdef" || word == "ifndef")
    {
      const bool outer = active();
      std::istringstream name(rest);
      std::string macro;
      name >> macro;
      const bool value = outer && (word == "if" ? evaluate() : (word == "ifdef") == (macros.count(macro) != 0));
      branches.push_back({ outer, value, value });
    }
    else if (word == "elif" || word == "else")
    {
      if (branches.empty())
      {
        throw std::runtime_error("#" + word + " without #if");
      }
      Branch& b = branches.back();
      b.Active = b.Outer && !b.Taken && (word == "else" || evaluate());
      b.Taken = b.Taken || b.Active;
    }
    else if (word == "endif")
    {
      if (branches.empty())
      {
        throw std::runtime_error("#endif without #if");
      }
      branches.pop_back();
    }
    else if (word == "define" && active())
    {
      std::istringstream definition(rest);
      std::string name, value;
      definition >> name >> value;
      const size_t open = name.find('(');
      if (open != std::string::npos)
      {
        // NAME(parameter) body: the body is the rest of the line.
        const size_t bodyStart = rest.find(')', rest.find(name.substr(0, open))) + 1;
        const size_t first = rest.find_first_not_of(" \t", bodyStart);
        functions[name.substr(0, open)] = { name.substr(open + 1, name.find(')') - open - 1),
                                            first == std::string::npos ? "" : rest.substr(first) };
      }
      else if (!value.empty() && (std::isdigit(static_cast<unsigned char>(value[0])) || value[0] == '-'))
      {
        macros[name] = std::stol(value);
      }
      else
      {
        macros[name] = 0;
      }
    }
  }
  if (!branches.empty())
  {
    throw std::runtime_error("#if without #endif");
  }
  return code;
}

#endif
