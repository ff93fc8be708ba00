#include "vtkShadeKitInputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace
{
const char* KindOfFile(mode_t mode)
{
  if (S_ISDIR(mode))
  {
    return "a directory";
  }
  if (S_ISFIFO(mode))
  {
    return "a FIFO";
  }
  if (S_ISCHR(mode))
  {
    return "a character device";
  }
  if (S_ISBLK(mode))
  {
    return "a block device";
  }
  if (S_ISSOCK(mode))
  {
    return "a socket";
  }
  return "not a regular file";
}

// Opens `path` for reading and checks it; the descriptor (>= 0) on success, -1 with `problem`.
int OpenChecked(const std::string& path, const char* what, std::uint64_t limit, std::uint64_t& size,
                std::string& problem)
{
  // O_NONBLOCK: opening a FIFO that has no writer returns at once instead of waiting for one.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0)
  {
    problem = path + ": cannot read the " + what + ": " + std::strerror(errno);
    return -1;
  }
  struct stat info;
  if (fstat(fd, &info) != 0)
  {
    problem = path + ": cannot read the " + what + ": " + std::strerror(errno);
    close(fd);
    return -1;
  }
  if (!S_ISREG(info.st_mode))
  {
    const char* kind = KindOfFile(info.st_mode);
    problem = path + ": cannot read the " + what + ": " +
      (std::strcmp(kind, "not a regular file") == 0 ? std::string(kind)
                                                    : std::string("it is ") + kind + ", not a regular file");
    close(fd);
    return -1;
  }
  size = static_cast<std::uint64_t>(info.st_size);
  if (size > limit)
  {
    problem = path + ": the " + std::string(what) + " is " + vtkShadeKitInputFile::DescribeSize(size) +
      ", more than the limit of " + vtkShadeKitInputFile::DescribeSize(limit);
    close(fd);
    return -1;
  }
  // Regular files never block; reads are plain from here on.
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitInputFile::Check(const std::string& path, const char* what, std::uint64_t limit, std::string& problem)
{
  std::uint64_t size = 0;
  const int fd = OpenChecked(path, what, limit, size, problem);
  if (fd < 0)
  {
    return false;
  }
  close(fd);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitInputFile::Read(const std::string& path, const char* what, std::uint64_t limit, std::string& contents,
                                std::string& problem)
{
  contents.clear();
  std::uint64_t size = 0;
  const int fd = OpenChecked(path, what, limit, size, problem);
  if (fd < 0)
  {
    return false;
  }
  try
  {
    contents.resize(static_cast<size_t>(size));
  }
  catch (const std::bad_alloc&)
  {
    problem = path + ": the " + std::string(what) + " (" + DescribeSize(size) + ") does not fit in memory";
    close(fd);
    return false;
  }
  // The file may change while it is read: take what is there, never more than it said at first.
  size_t done = 0;
  while (done < contents.size())
  {
    const ssize_t got = read(fd, &contents[done], contents.size() - done);
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got < 0)
    {
      problem = path + ": cannot read the " + std::string(what) + ": " + std::strerror(errno);
      close(fd);
      contents.clear();
      return false;
    }
    if (got == 0)
    {
      break; // shrank while read
    }
    done += static_cast<size_t>(got);
  }
  contents.resize(done);
  close(fd);
  return true;
}

//------------------------------------------------------------------------------
std::string vtkShadeKitInputFile::DescribeSize(std::uint64_t bytes)
{
  const char* const units[] = { "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
  if (bytes < 1024)
  {
    return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  }
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 5)
  {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof(text), value < 10 ? "%.1f %s" : "%.0f %s", value, units[unit]);
  return text;
}
