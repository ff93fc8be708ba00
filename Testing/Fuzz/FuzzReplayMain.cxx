// A main() for the fuzz targets where libFuzzer is not available (GCC builds): runs the target
// once on every file given, or every file in every folder given, as libFuzzer does with files.
// `make test` uses it to run each target over its corpus in the ordinary build.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);

namespace
{
void Collect(const std::string& path, std::vector<std::string>& files)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    return;
  }
  if (!S_ISDIR(info.st_mode))
  {
    files.push_back(path);
    return;
  }
  if (DIR* dir = opendir(path.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      const std::string name = entry->d_name;
      if (name != "." && name != "..")
      {
        Collect(path + "/" + name, files);
      }
    }
    closedir(dir);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    Collect(argv[i], files);
  }
  std::sort(files.begin(), files.end());
  for (const std::string& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("ran %zu inputs\n", files.size());
  return files.empty() ? 1 : 0;
}
