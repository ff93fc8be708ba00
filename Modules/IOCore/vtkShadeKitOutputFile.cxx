#include "vtkShadeKitOutputFile.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace
{
// The extension to keep (".png"); none when the name has no short, plain one.
std::string Extension(const std::string& base)
{
  const size_t dot = base.find_last_of('.');
  if (dot == std::string::npos || dot == 0 || base.size() - dot > 8)
  {
    return std::string();
  }
  return base.substr(dot);
}

mode_t CurrentUmask()
{
  const mode_t mask = umask(0);
  umask(mask);
  return mask;
}
} // namespace

//------------------------------------------------------------------------------
vtkShadeKitOutputFile::~vtkShadeKitOutputFile()
{
  this->Discard();
}

//------------------------------------------------------------------------------
bool vtkShadeKitOutputFile::Open(const std::string& target, std::string& problem)
{
  this->Discard();
  if (target.empty() || target.back() == '/')
  {
    problem = (target.empty() ? std::string("''") : target) + ": not a file name";
    return false;
  }
  const size_t slash = target.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : target.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  const std::string extension = Extension(base);
  std::string pattern = folder + ".sk-XXXXXX" + extension;
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkostemps(name.data(), static_cast<int>(extension.size()), O_CLOEXEC);
  if (fd < 0)
  {
    problem = target + ": cannot write the file: " + std::strerror(errno);
    return false;
  }
  // mkostemps() makes the file 0600; an output file gets the usual 0666 less the umask.
  fchmod(fd, 0666 & ~CurrentUmask());
  this->Stream = fdopen(fd, "wb");
  if (!this->Stream)
  {
    problem = target + ": cannot write the file: " + std::strerror(errno);
    close(fd);
    unlink(name.data());
    return false;
  }
  this->Target = target;
  this->Temporary = name.data();
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitOutputFile::Write(const std::string& text, std::string& problem)
{
  if (!this->Stream)
  {
    problem = this->Target + ": the file is not open";
    return false;
  }
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), this->Stream) != text.size())
  {
    problem = this->Target + ": cannot write the file: " + std::strerror(errno);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitOutputFile::Commit(std::string& problem)
{
  if (!this->Stream)
  {
    problem = this->Target + ": the file is not open";
    return false;
  }
  const bool flushed = std::fflush(this->Stream) == 0 && !std::ferror(this->Stream);
  const int error = errno;
  const bool closed = std::fclose(this->Stream) == 0;
  this->Stream = nullptr;
  if (!flushed || !closed)
  {
    problem = this->Target + ": cannot write the file: " + std::strerror(flushed ? errno : error);
    this->Discard();
    return false;
  }
  if (std::rename(this->Temporary.c_str(), this->Target.c_str()) != 0)
  {
    problem = this->Target + ": cannot put the finished file in place: " + std::strerror(errno);
    this->Discard();
    return false;
  }
  this->Temporary.clear();
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitOutputFile::Discard()
{
  if (this->Stream)
  {
    std::fclose(this->Stream);
    this->Stream = nullptr;
  }
  if (!this->Temporary.empty())
  {
    unlink(this->Temporary.c_str());
    this->Temporary.clear();
  }
}

//------------------------------------------------------------------------------
bool vtkShadeKitOutputFile::WriteWhole(const std::string& target, const std::string& text, std::string& problem)
{
  vtkShadeKitOutputFile file;
  return file.Open(target, problem) && file.Write(text, problem) && file.Commit(problem);
}
