#include "vtkShadeKitPathPolicy.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <vector>

//------------------------------------------------------------------------------
std::string vtkShadeKitPathPolicy::FolderOf(const std::string& fileName)
{
  const size_t slash = fileName.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : fileName.substr(0, slash));
}

//------------------------------------------------------------------------------
std::string vtkShadeKitPathPolicy::Canonical(const std::string& path)
{
  char* resolved = realpath(path.c_str(), nullptr);
  if (!resolved)
  {
    return std::string();
  }
  std::string out = resolved;
  std::free(resolved);
  return out;
}

//------------------------------------------------------------------------------
// Where `path` would be if it existed: its longest existing prefix resolved (links and all), and
// the rest of it applied lexically ("..": up one). So that a path that leaves the roots is refused
// as such whether or not it exists, and telling the two apart reveals nothing outside.
std::string vtkShadeKitPathPolicy::Intended(const std::string& path)
{
  std::vector<std::string> rest;
  std::string prefix = path;
  std::string resolved;
  while (true)
  {
    resolved = Canonical(prefix.empty() ? "." : prefix);
    if (!resolved.empty())
    {
      break;
    }
    const size_t slash = prefix.find_last_of('/');
    if (slash == std::string::npos)
    {
      rest.push_back(prefix);
      prefix.clear();
    }
    else
    {
      rest.push_back(prefix.substr(slash + 1));
      prefix = slash == 0 ? "/" : prefix.substr(0, slash);
      if (prefix == "/" && Canonical(prefix).empty())
      {
        return std::string();
      }
    }
  }
  for (auto part = rest.rbegin(); part != rest.rend(); ++part)
  {
    if (part->empty() || *part == ".")
    {
      continue;
    }
    if (*part == "..")
    {
      const size_t slash = resolved.find_last_of('/');
      resolved = slash == 0 || slash == std::string::npos ? "/" : resolved.substr(0, slash);
      continue;
    }
    resolved += (resolved == "/" ? "" : "/") + *part;
  }
  return resolved;
}

//------------------------------------------------------------------------------
void vtkShadeKitPathPolicy::AddRoot(const std::string& folder, const std::string& name)
{
  const std::string canonical = Canonical(folder);
  if (!canonical.empty()) // a root that does not exist holds nothing to allow
  {
    this->Roots.push_back({ canonical, name });
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitPathPolicy::Allows(const std::string& path, std::string& problem) const
{
  if (this->AllowAnyPath)
  {
    return true;
  }
  const std::string target = Intended(path);
  if (target.empty())
  {
    problem = path + ": " + std::strerror(errno);
    return false;
  }
  for (const Root& root : this->Roots)
  {
    const bool inside = root.Folder == "/" ||
      (target.size() > root.Folder.size() && target.compare(0, root.Folder.size(), root.Folder) == 0 &&
       target[root.Folder.size()] == '/');
    if (inside)
    {
      return true;
    }
  }
  std::string names;
  for (size_t i = 0; i < this->Roots.size(); ++i)
  {
    names += (i == 0 ? "" : i + 1 == this->Roots.size() ? " or " : ", ") + this->Roots[i].Name;
  }
  problem = path +
    ": refused: " + (target != path ? "it resolves to " + target + ", which is " : std::string("it is ")) + "outside " +
    (names.empty() ? std::string("every allowed folder") : names) + " (--allow-any-path allows it)";
  return false;
}

//------------------------------------------------------------------------------
bool vtkShadeKitPathPolicy::Resolve(const std::string& reference, const std::string& baseFolder, std::string& path,
                                    std::string& problem) const
{
  if (reference.empty())
  {
    problem = "an empty file name";
    return false;
  }
  if (reference.find('\0') != std::string::npos)
  {
    problem = "a file name with a NUL character";
    return false;
  }
  path = reference[0] == '/' ? reference : (baseFolder == "/" ? "/" : baseFolder + "/") + reference;
  // Confinement first: a path outside the roots is refused whether or not it exists.
  if (!this->Allows(path, problem))
  {
    return false;
  }
  if (Canonical(path).empty())
  {
    problem = path + ": cannot read the file: " + std::strerror(errno);
    return false;
  }
  return true;
}
