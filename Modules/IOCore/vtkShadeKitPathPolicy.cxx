#include "vtkShadeKitPathPolicy.h"

#include <climits>
#include <cstdlib>
#include <cstring>
#include <cerrno>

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
  const std::string target = Canonical(path);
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
  problem = path + ": refused: " + (target != path ? "it resolves to " + target + ", which is " : std::string("it is ")) +
    "outside " + (names.empty() ? std::string("every allowed folder") : names) +
    " (--allow-any-path allows it)";
  return false;
}

//------------------------------------------------------------------------------
bool vtkShadeKitPathPolicy::Resolve(const std::string& reference, const std::string& baseFolder,
  std::string& path, std::string& problem) const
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
  if (Canonical(path).empty())
  {
    problem = path + ": cannot read the file: " + std::strerror(errno);
    return false;
  }
  return this->Allows(path, problem);
}
