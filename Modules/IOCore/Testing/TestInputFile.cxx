// vtkShadeKitInputFile: only regular files, within their limit, are read; everything else is
// refused at once with the file and the reason, never waited on.
#include "vtkShadeKitInputFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
std::string Temp(const std::string& name)
{
  return std::string(SHADEKIT_TEST_TEMP_DIR) + "/iocore-" + std::to_string(getpid()) + "-" + name;
}

void ExpectRefused(const std::string& path, std::uint64_t limit, const std::string& words)
{
  std::string contents = "left over", problem;
  EXPECT_FALSE(vtkShadeKitInputFile::Read(path, "scene file", limit, contents, problem)) << path;
  EXPECT_TRUE(contents.empty());
  EXPECT_EQ(problem.rfind(path, 0), 0u) << problem;
  EXPECT_NE(problem.find(words), std::string::npos) << problem;
  EXPECT_FALSE(vtkShadeKitInputFile::Check(path, "scene file", limit, problem));
}
} // namespace

TEST(InputFile, ReadsARegularFileWhole)
{
  const std::string path = Temp("whole.txt");
  const std::string text("line 1\nbinary \0 byte\n", 21);
  std::ofstream(path, std::ios::binary) << text;
  std::string contents, problem;
  ASSERT_TRUE(vtkShadeKitInputFile::Read(path, "scene file", 1024, contents, problem)) << problem;
  EXPECT_EQ(contents, text);
  EXPECT_TRUE(vtkShadeKitInputFile::Check(path, "scene file", 1024, problem));
}

TEST(InputFile, ReadsAnEmptyFile)
{
  const std::string path = Temp("empty.txt");
  std::ofstream(path).close();
  std::string contents, problem;
  ASSERT_TRUE(vtkShadeKitInputFile::Read(path, "scene file", 1024, contents, problem)) << problem;
  EXPECT_TRUE(contents.empty());
}

TEST(InputFile, RefusesAMissingFile)
{
  ExpectRefused(Temp("missing.json"), 1024, "No such file");
}

TEST(InputFile, RefusesADirectory)
{
  const std::string dir = Temp("folder.json");
  mkdir(dir.c_str(), 0755);
  ExpectRefused(dir, 1024, "it is a directory, not a regular file");
}

TEST(InputFile, RefusesAFifoWithoutWaitingForAWriter)
{
  const std::string fifo = Temp("pipe.json");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(fifo, 1024, "it is a FIFO, not a regular file");
  unlink(fifo.c_str());
}

TEST(InputFile, RefusesDevices)
{
  ExpectRefused("/dev/zero", 1024, "it is a character device");
  ExpectRefused("/dev/null", 1024, "it is a character device");
}

TEST(InputFile, RefusesAFileOverItsLimitBeforeReadingIt)
{
  const std::string path = Temp("big.json");
  std::ofstream(path) << std::string(2000, 'x');
  ExpectRefused(path, 1999, "is 2.0 KiB, more than the limit of 2.0 KiB");
  std::string contents, problem;
  EXPECT_TRUE(vtkShadeKitInputFile::Read(path, "scene file", 2000, contents, problem)) << problem;
  EXPECT_EQ(contents.size(), 2000u);
}

TEST(InputFile, DescribesSizes)
{
  EXPECT_EQ(vtkShadeKitInputFile::DescribeSize(1), "1 byte");
  EXPECT_EQ(vtkShadeKitInputFile::DescribeSize(300), "300 bytes");
  EXPECT_EQ(vtkShadeKitInputFile::DescribeSize(16ull << 20), "16 MiB");
  EXPECT_EQ(vtkShadeKitInputFile::DescribeSize(3ull << 29), "1.5 GiB");
}
