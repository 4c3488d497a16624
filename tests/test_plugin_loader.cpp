// The loader refuses broken libraries by name (tests/tables/bad_plugins.csv), keeps a
// library loaded while its objects live, and searches in the documented order.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <hebbsim/testing.hpp>

#include "plugin_loader.hpp"
#include "test_support.hpp"

using namespace hebbsim;
using namespace hebbsim::test;

TEST(PluginLoader, RefusesBrokenLibrariesNamingTheFile) {
  const std::vector<CsvRow> table = read_table(kTables + "/bad_plugins.csv");
  ASSERT_FALSE(table.empty());
  PluginLoader loader({kTestPlugins}, {});
  for (const CsvRow& row : table) {
    const std::string path = kTestPlugins + "/" + row.str("library");
    try {
      (void)loader.open(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const PluginError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(row.str("fragment")), std::string::npos) << what;
    }
  }
}

TEST(PluginLoader, ScanListsGoodPluginsAndRefusalsWithoutCrashing) {
  PluginLoader loader({kTestPlugins}, {});
  const PluginLoader::Scan& scan = loader.scan();
  bool found = false;
  for (const auto& p : scan.found) found |= (p.name == "test_task" && p.kind == Kind::Task);
  EXPECT_TRUE(found);
  EXPECT_GE(scan.refused.size(), 5u);
}

TEST(PluginLoader, ObjectKeepsItsLibraryLoaded) {
  std::shared_ptr<Plugin> task;
  std::vector<ParamSpec> specs;
  {
    PluginLoader loader({kTestPlugins}, {});
    PluginType lib = loader.find("test_task");
    specs = lib.parameters;
    task = lib.create();
  }  // the loader and the library handle are gone; the object must still work
  hebbsim::testing::TestRun run;
  Node given = parse_yaml_string("{label: x, p_success: 1.0, max_s: 0.0}", "test");
  run.add("task", Kind::Task, task, Params(specs, given, "test_task"));
  run.start();
  const hebbsim::testing::TestRun::Attempt a = run.attempt();
  EXPECT_TRUE(a.success);
  EXPECT_EQ(a.reason, "drawn success");
}

TEST(PluginLoader, SearchOrderIsFlagThenEnvironmentThenExperimentThenBuild) {
  setenv("HEBBSIM_PLUGIN_PATH", "/env/a:/env/b", 1);
  PluginLoader loader({"/flag"}, {"/experiment"});
  unsetenv("HEBBSIM_PLUGIN_PATH");
  const auto& p = loader.search_path();
  ASSERT_GE(p.size(), 5u);
  EXPECT_EQ(p[0], "/flag");
  EXPECT_EQ(p[1], "/env/a");
  EXPECT_EQ(p[2], "/env/b");
  EXPECT_EQ(p[3], "/experiment");
  EXPECT_EQ(p[4], std::string(HEBBSIM_BINARY_DIR) + "/plugins");
}

TEST(PluginLoader, MissingPluginNamesEveryDirectorySearched) {
  PluginLoader loader({kTestPlugins, "/nonexistent/dir"}, {});
  try {
    loader.find("test_tak");
    FAIL();
  } catch (const PluginError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("did you mean 'test_task'?"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/dir: (no such directory)"), std::string::npos) << what;
  }
}

TEST(PluginLoader, AShadowedPluginIsReportedNotHidden) {
  const std::string dir = ::testing::TempDir() + "/shadow";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kTestPlugins + "/libhebbsim_test_task.so",
                             dir + "/libhebbsim_test_task.so",
                             std::filesystem::copy_options::overwrite_existing);
  PluginLoader loader({dir, kTestPlugins}, {});
  EXPECT_EQ(loader.find("test_task").path, dir + "/libhebbsim_test_task.so") << "the first wins";
  const auto& shadowed = loader.scan().shadowed;
  ASSERT_EQ(shadowed.size(), 1u);
  EXPECT_NE(shadowed[0].find("plugin 'test_task' of " + kTestPlugins), std::string::npos)
      << shadowed[0];
  std::filesystem::remove_all(dir);
}

TEST(PluginLoader, OneLibraryRegistersSeveralPlugins) {
  PluginLoader loader({}, {});
  EXPECT_EQ(loader.find("predictive_hebbian").path, loader.find("hebbian").path);
  EXPECT_EQ(loader.find("hebbian").kind, Kind::Network);
}
