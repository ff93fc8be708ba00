// vtkShadeKitOutputFile: complete files or none, a temporary name nobody can plant, short enough
// for any legal target name.
#include "vtkShadeKitOutputFile.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
std::string Folder(const std::string& name)
{
  const std::string dir = std::string(SHADEKIT_TEST_TEMP_DIR) + "/out-" + std::to_string(getpid()) + "-" + name;
  mkdir(dir.c_str(), 0755);
  return dir;
}

std::vector<std::string> Entries(const std::string& dir)
{
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n != "." && n != "..")
      {
        names.push_back(n);
      }
    }
    closedir(d);
  }
  return names;
}

std::string Contents(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

TEST(OutputFile, WritesThroughATemporaryNameKeepingTheExtension)
{
  const std::string dir = Folder("basic");
  vtkShadeKitOutputFile file;
  std::string problem;
  ASSERT_TRUE(file.Open(dir + "/result.csv", problem)) << problem;
  const std::string temporary = file.GetTemporaryPath();
  EXPECT_EQ(temporary.rfind(dir + "/.sk-", 0), 0u) << temporary;
  EXPECT_EQ(temporary.substr(temporary.size() - 4), ".csv");
  ASSERT_TRUE(file.Write("a,b\n", problem));
  EXPECT_FALSE(std::ifstream(dir + "/result.csv").good()) << "visible before Commit()";
  ASSERT_TRUE(file.Commit(problem)) << problem;
  EXPECT_EQ(Contents(dir + "/result.csv"), "a,b\n");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{ "result.csv" });
}

TEST(OutputFile, LeavesNothingWhenNotCommitted)
{
  const std::string dir = Folder("discard");
  {
    vtkShadeKitOutputFile file;
    std::string problem;
    ASSERT_TRUE(file.Open(dir + "/image.png", problem));
    ASSERT_TRUE(file.Write("partial", problem));
  }
  EXPECT_TRUE(Entries(dir).empty());
}

TEST(OutputFile, NeverWritesThroughAPlantedLink)
{
  const std::string dir = Folder("link");
  const std::string victim = dir + "/victim.txt";
  std::ofstream(victim) << "precious";
  // A link at the target is replaced by the new file, not followed.
  const std::string target = dir + "/out.txt";
  ASSERT_EQ(symlink(victim.c_str(), target.c_str()), 0);
  std::string problem;
  ASSERT_TRUE(vtkShadeKitOutputFile::WriteWhole(target, "new", problem)) << problem;
  EXPECT_EQ(Contents(victim), "precious");
  EXPECT_EQ(Contents(target), "new");
  struct stat info;
  ASSERT_EQ(lstat(target.c_str(), &info), 0);
  EXPECT_TRUE(S_ISREG(info.st_mode));
}

TEST(OutputFile, TemporaryNamesAreUnpredictable)
{
  const std::string dir = Folder("unique");
  vtkShadeKitOutputFile a, b;
  std::string problem;
  ASSERT_TRUE(a.Open(dir + "/x.png", problem));
  ASSERT_TRUE(b.Open(dir + "/x.png", problem));
  EXPECT_NE(a.GetTemporaryPath(), b.GetTemporaryPath());
  const std::string name = a.GetTemporaryPath().substr(dir.size() + 1);
  EXPECT_EQ(name.find(std::to_string(getpid())), std::string::npos) << name;
  EXPECT_LE(name.size(), 14u) << name;
}

TEST(OutputFile, WorksForTheLongestLegalName)
{
  const std::string dir = Folder("long");
  const std::string name = std::string(251, 'n') + ".png"; // 255 characters
  std::string problem;
  ASSERT_TRUE(vtkShadeKitOutputFile::WriteWhole(dir + "/" + name, "png", problem)) << problem;
  EXPECT_EQ(Entries(dir), std::vector<std::string>{ name });
}

TEST(OutputFile, FailsCleanlyWhereNothingCanBeWritten)
{
  std::string problem;
  EXPECT_FALSE(vtkShadeKitOutputFile::WriteWhole("/nonexistent-dir/out.png", "x", problem));
  EXPECT_NE(problem.find("/nonexistent-dir/out.png: cannot write the file"), std::string::npos) << problem;
  const std::string dir = Folder("isdir");
  mkdir((dir + "/taken.png").c_str(), 0755);
  EXPECT_FALSE(vtkShadeKitOutputFile::WriteWhole(dir + "/taken.png", "x", problem));
  EXPECT_NE(problem.find("taken.png: cannot put the finished file in place"), std::string::npos) << problem;
  EXPECT_EQ(Entries(dir), std::vector<std::string>{ "taken.png" });
}

TEST(OutputFile, KeepsTheUsualPermissions)
{
  const std::string dir = Folder("mode");
  const mode_t old = umask(022);
  std::string problem;
  ASSERT_TRUE(vtkShadeKitOutputFile::WriteWhole(dir + "/m.txt", "x", problem));
  umask(old);
  struct stat info;
  ASSERT_EQ(stat((dir + "/m.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}
