#include "vtkShadeKitImageBackend.h"

#include <dlfcn.h>

#include <mutex>

namespace
{
// The folder of the shared object (or executable) this code is linked into.
std::string OwnFolder()
{
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&vtkShadeKitImageBackend::Get), &info) == 0 || !info.dli_fname)
  {
    return std::string();
  }
  const std::string self(info.dli_fname);
  const std::size_t slash = self.rfind('/');
  return slash == std::string::npos ? std::string(".") : self.substr(0, slash);
}

struct Loaded
{
  vtkShadeKitImageBackend* Backend = nullptr;
  std::string Problem;
};

Loaded Load()
{
  Loaded result;
  const std::string folder = OwnFolder();
  // Beside this library (lib/ of the build tree or of an install), or, when this code is linked
  // statically into an executable in bin/, in ../lib.
  std::string tried;
  for (const std::string& dir : { folder, folder + "/../lib" })
  {
    const std::string path = dir + "/" + vtkShadeKitImageBackend::LibraryName;
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library)
    {
      tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
      continue;
    }
    using Entry = vtkShadeKitImageBackend* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(library, vtkShadeKitImageBackend::EntryPoint));
    result.Backend = entry ? entry() : nullptr;
    if (!result.Backend)
    {
      result.Problem =
        path + ": not ShadeKit's image library (no " + std::string(vtkShadeKitImageBackend::EntryPoint) + ")";
    }
    return result; // kept loaded for the process's life
  }
  result.Problem =
    std::string("cannot load ShadeKit's image library (") + vtkShadeKitImageBackend::LibraryName + "): " + tried;
  return result;
}
} // namespace

vtkShadeKitImageBackend* vtkShadeKitImageBackend::Get(std::string& problem)
{
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = Load(); });
  if (!loaded.Backend)
  {
    problem = loaded.Problem;
  }
  return loaded.Backend;
}
