/**
 * @class vtkShadeKitPathPolicy
 * @brief Where a scene may read files from: its own folder and the data roots it names.
 *
 * A scene file is input from someone else as often as not. By default every file it refers to
 * (meshes, an OBJ's material library, glTF buffers and images, later textures and volumes) must
 * lie under one of the policy's roots once every symbolic link is resolved: a link is judged by
 * where it points, and `..` or an absolute path that leaves the roots is refused. SetAllowAnyPath()
 * lifts the confinement (the CLI's --allow-any-path).
 *
 * A path in a file is resolved against the folder of the file that names it, as written (the
 * folder of a symbolic link, not of its target): that is what a user reading the file expects.
 */
#ifndef vtkShadeKitPathPolicy_h
#define vtkShadeKitPathPolicy_h

#include "ShadeKitIOCoreModule.h" // for the export macro

#include <string> // for paths
#include <vector> // for the roots

class SHADEKITIOCORE_EXPORT vtkShadeKitPathPolicy
{
public:
  /** A folder files may be read from, and how messages name it ("the scene's folder", "@cgal"). */
  void AddRoot(const std::string& folder, const std::string& name);
  void SetAllowAnyPath(bool allow) { this->AllowAnyPath = allow; }
  bool GetAllowAnyPath() const { return this->AllowAnyPath; }

  /**
   * Resolves `reference`, as written in `referrer` (a file, for messages), relative to
   * `baseFolder`. On success `path` is the path to open (as joined, not canonicalised, so that
   * messages show what the user wrote). False, with `problem`, when the file does not exist or lies
   * outside every root.
   */
  bool Resolve(const std::string& reference, const std::string& baseFolder, std::string& path,
               std::string& problem) const;

  /** True when `path` (existing or not) lies under a root, or confinement is off. */
  bool Allows(const std::string& path, std::string& problem) const;

  /** The folder part of a file name: "a/b.json" -> "a", "b.json" -> ".", "/b" -> "/". */
  static std::string FolderOf(const std::string& fileName);
  /** realpath(), or an empty string when the path does not resolve. */
  static std::string Canonical(const std::string& path);
  /** Where `path` leads once its existing part is resolved and the rest applied lexically. */
  static std::string Intended(const std::string& path);

private:
  struct Root
  {
    std::string Folder; // canonical, without a trailing slash (but "/" itself)
    std::string Name;
  };
  std::vector<Root> Roots;
  bool AllowAnyPath = false;
};

#endif
