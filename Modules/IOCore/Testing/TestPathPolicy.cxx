// vtkShadeKitPathPolicy: files under the roots are allowed, wherever they are reached from;
// anything that leaves them (.., an absolute path, a symbolic link pointing out) is refused.
#include "vtkShadeKitPathPolicy.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
struct Tree
{
  std::string Top, Scene, Data, Outside;
  Tree()
  {
    this->Top = std::string(SHADEKIT_TEST_TEMP_DIR) + "/policy-" + std::to_string(getpid());
    this->Scene = this->Top + "/scene";
    this->Data = this->Top + "/data";
    this->Outside = this->Top + "/outside";
    for (const std::string& dir : { this->Top, this->Scene, this->Scene + "/meshes", this->Data, this->Outside })
    {
      mkdir(dir.c_str(), 0755);
    }
    for (const std::string& file :
         { this->Scene + "/meshes/a.obj", this->Data + "/d.off", this->Outside + "/secret.obj" })
    {
      std::ofstream(file) << "x";
    }
    unlink((this->Scene + "/link_out.obj").c_str());
    unlink((this->Outside + "/link_in.obj").c_str());
    symlink((this->Outside + "/secret.obj").c_str(), (this->Scene + "/link_out.obj").c_str());
    symlink((this->Scene + "/meshes/a.obj").c_str(), (this->Outside + "/link_in.obj").c_str());
  }
  vtkShadeKitPathPolicy Policy() const
  {
    vtkShadeKitPathPolicy policy;
    policy.AddRoot(this->Scene, "the scene's folder");
    policy.AddRoot(this->Data, "@data");
    return policy;
  }
};
} // namespace

TEST(PathPolicy, AllowsFilesUnderItsRoots)
{
  Tree tree;
  const auto policy = tree.Policy();
  std::string path, problem;
  EXPECT_TRUE(policy.Resolve("meshes/a.obj", tree.Scene, path, problem)) << problem;
  EXPECT_EQ(path, tree.Scene + "/meshes/a.obj");
  EXPECT_TRUE(policy.Resolve("meshes/../meshes/./a.obj", tree.Scene, path, problem)) << problem;
  EXPECT_TRUE(policy.Resolve(tree.Data + "/d.off", tree.Scene, path, problem)) << problem;
  EXPECT_TRUE(policy.Resolve("../data/d.off", tree.Scene, path, problem)) << problem; // another root
}

TEST(PathPolicy, RefusesWhatLeavesThem)
{
  Tree tree;
  const auto policy = tree.Policy();
  std::string path, problem;
  EXPECT_FALSE(policy.Resolve("../outside/secret.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("outside the scene's folder or @data (--allow-any-path allows it)"), std::string::npos)
    << problem;
  EXPECT_FALSE(policy.Resolve(tree.Outside + "/secret.obj", tree.Scene, path, problem));
  EXPECT_FALSE(policy.Resolve("/etc/passwd", tree.Scene, path, problem));
  EXPECT_NE(problem.find("/etc/passwd: refused"), std::string::npos) << problem;
}

TEST(PathPolicy, JudgesASymbolicLinkByWhereItPoints)
{
  Tree tree;
  const auto policy = tree.Policy();
  std::string path, problem;
  EXPECT_FALSE(policy.Resolve("link_out.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("resolves to " + tree.Outside + "/secret.obj"), std::string::npos) << problem;
  // A link from outside that points in is allowed: what is read lies inside.
  EXPECT_TRUE(policy.Resolve(tree.Outside + "/link_in.obj", tree.Scene, path, problem)) << problem;
}

TEST(PathPolicy, RefusesAPathOutsideWhetherOrNotItExists)
{
  Tree tree;
  const auto policy = tree.Policy();
  std::string path, problem;
  EXPECT_FALSE(policy.Resolve("../outside/missing.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("refused"), std::string::npos) << problem;
  EXPECT_FALSE(policy.Resolve("../../../../../../no/such/dir/x.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("refused"), std::string::npos) << problem;
  // Inside but missing: the file does not exist.
  EXPECT_FALSE(policy.Resolve("meshes/../missing.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("No such file"), std::string::npos) << problem;
  EXPECT_EQ(vtkShadeKitPathPolicy::Intended(tree.Scene + "/a/../b/./c.obj"),
            vtkShadeKitPathPolicy::Canonical(tree.Scene) + "/b/c.obj");
}

TEST(PathPolicy, AllowAnyPathLiftsIt)
{
  Tree tree;
  auto policy = tree.Policy();
  policy.SetAllowAnyPath(true);
  std::string path, problem;
  EXPECT_TRUE(policy.Resolve("../outside/secret.obj", tree.Scene, path, problem)) << problem;
  EXPECT_TRUE(policy.Resolve("link_out.obj", tree.Scene, path, problem)) << problem;
}

TEST(PathPolicy, MissingAndEmptyNames)
{
  Tree tree;
  const auto policy = tree.Policy();
  std::string path, problem;
  EXPECT_FALSE(policy.Resolve("meshes/none.obj", tree.Scene, path, problem));
  EXPECT_NE(problem.find("meshes/none.obj: cannot read the file: No such file"), std::string::npos) << problem;
  EXPECT_FALSE(policy.Resolve("", tree.Scene, path, problem));
  EXPECT_FALSE(policy.Resolve(std::string("a\0b", 3), tree.Scene, path, problem));
}

TEST(PathPolicy, FolderOf)
{
  EXPECT_EQ(vtkShadeKitPathPolicy::FolderOf("a/b.json"), "a");
  EXPECT_EQ(vtkShadeKitPathPolicy::FolderOf("b.json"), ".");
  EXPECT_EQ(vtkShadeKitPathPolicy::FolderOf("/b.json"), "/");
}
