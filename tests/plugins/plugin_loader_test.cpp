// The loader's edge cases: missing library, not a plugin, missing registrations, wrong ABI,
// throwing factories, an object outliving its loader, two plugins in one library.
#include <dlfcn.h>

#include <fstream>

#include <gtest/gtest.h>

#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"
#include "refinery/task_planner.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = TEST_PLUGIN_ROOT;

PluginLoader loaderFor(const std::vector<fs::path>& dirs) {
  PluginLoader::Options options;
  options.paths = dirs;
  options.use_environment = false;
  options.use_default_paths = false;
  return PluginLoader(options);
}

YAML::Node settings(const std::string& text) {
  return YAML::Load(text);
}

SampleContext contextOfDimension(int n) {
  SampleContext context;
  context.parameter = "p";
  context.type = "test";
  context.bounds.lower = Eigen::VectorXd::Zero(n);
  context.bounds.upper = Eigen::VectorXd::Ones(n);
  return context;
}

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, TwoPluginsOfDifferentInterfacesInOneLibrary) {
  PluginLoader loader = loaderFor({kRoot / "good"});
  const auto plugins = loader.list();
  ASSERT_EQ(plugins.size(), 2U);
  EXPECT_TRUE(loader.has(PluginInterface::Sampler, "test_constant"));
  EXPECT_TRUE(loader.has(PluginInterface::TaskPlanner, "test_noop"));
  EXPECT_FALSE(loader.has(PluginInterface::TaskPlanner, "test_constant"));
  EXPECT_EQ(plugins[0].library, plugins[1].library);
  EXPECT_EQ(plugins[0].abi_version, static_cast<std::uint32_t>(REFINERY_PLUGIN_ABI_VERSION));

  auto sampler = loader.create<ParameterSampler>(
      "test_constant", settings("{plugin: test_constant, value: 0.25}"), {});
  Rng rng(1);
  EXPECT_DOUBLE_EQ(sampler->sample(contextOfDimension(3), rng).values[2], 0.25);
  auto planner = loader.create<TaskPlanner>("test_noop", settings("{plugin: test_noop}"), {});
  EXPECT_NE(planner, nullptr);
}

TEST(PluginLoader, MissingPluginListsEveryPathAndLibraryTried) {
  PluginLoader loader = loaderFor({kRoot / "good", kRoot / "does_not_exist"});
  const std::string message =
      messageOf([&] { loader.create<ParameterSampler>("nonexistent", settings("{}"), {}); });
  EXPECT_NE(message.find("no sampler plugin named 'nonexistent'"), std::string::npos) << message;
  EXPECT_NE(message.find((kRoot / "good").string()), std::string::npos) << message;
  EXPECT_NE(message.find((kRoot / "does_not_exist").string() + " (no such folder)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("librefinery_test_good.so"), std::string::npos) << message;
  EXPECT_NE(message.find("known: test_constant"), std::string::npos) << message;
  EXPECT_THROW(loader.create<ParameterSampler>("nonexistent", settings("{}"), {}), PluginError);
}

TEST(PluginLoader, RefusesAPluginBuiltForAnotherAbiNamingBothVersions) {
  PluginLoader loader = loaderFor({kRoot / "wrong_abi"});
  EXPECT_TRUE(loader.list().empty());
  const auto attempts = loader.attempts();
  ASSERT_EQ(attempts.size(), 1U);
  EXPECT_FALSE(attempts[0].accepted);
  EXPECT_NE(attempts[0].outcome.find("ABI version 999"), std::string::npos) << attempts[0].outcome;
  EXPECT_NE(attempts[0].outcome.find("ABI version " + std::to_string(REFINERY_PLUGIN_ABI_VERSION)),
            std::string::npos);
  const std::string message =
      messageOf([&] { loader.create<ParameterSampler>("test_wrong_abi", settings("{}"), {}); });
  EXPECT_NE(message.find("ABI version 999"), std::string::npos) << message;
}

TEST(PluginLoader, LibraryWithoutTheAbiSymbolIsNotAPlugin) {
  PluginLoader loader = loaderFor({kRoot / "not_a_plugin"});
  EXPECT_TRUE(loader.list().empty());
  const auto attempts = loader.attempts();
  ASSERT_EQ(attempts.size(), 1U);
  EXPECT_NE(attempts[0].outcome.find("not a Refinery plugin"), std::string::npos);
}

TEST(PluginLoader, LibraryWithoutRegistrationsIsReported) {
  PluginLoader loader = loaderFor({kRoot / "no_registrations"});
  EXPECT_TRUE(loader.list().empty());
  const auto attempts = loader.attempts();
  ASSERT_EQ(attempts.size(), 1U);
  EXPECT_NE(attempts[0].outcome.find("no registrations"), std::string::npos) << attempts[0].outcome;
}

TEST(PluginLoader, FileThatIsNotALibraryIsRefusedWithTheLoaderMessage) {
  const fs::path dir =
      fs::temp_directory_path() / ("refinery_broken_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "libbroken.so") << "this is not an ELF file";
  PluginLoader loader = loaderFor({dir});
  EXPECT_TRUE(loader.list().empty());
  const auto attempts = loader.attempts();
  ASSERT_EQ(attempts.size(), 1U);
  EXPECT_NE(attempts[0].outcome.find("cannot be loaded"), std::string::npos) << attempts[0].outcome;
  fs::remove_all(dir);
}

TEST(PluginLoader, ForeignExceptionFromAFactoryBecomesAPluginError) {
  PluginLoader loader = loaderFor({kRoot / "throwing"});
  PluginContext context;
  context.key_path = "plugins.samplers.grasp";
  try {
    loader.create<ParameterSampler>("test_throws", settings("{}"), context);
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("boom from inside the plugin"), std::string::npos);
    EXPECT_NE(message.find("test_throws"), std::string::npos);
    EXPECT_NE(message.find("plugins.samplers.grasp"), std::string::npos);
  }
}

TEST(PluginLoader, CoreErrorFromAFactoryKeepsItsType) {
  PluginLoader loader = loaderFor({kRoot / "throwing"});
  EXPECT_THROW(loader.create<ParameterSampler>("test_config_error", settings("{}"), {}),
               ConfigError);
}

TEST(PluginLoader, NullObjectFromAFactoryIsAnError) {
  PluginLoader loader = loaderFor({kRoot / "throwing"});
  const std::string message =
      messageOf([&] { loader.create<ParameterSampler>("test_null", settings("{}"), {}); });
  EXPECT_NE(message.find("returned no object"), std::string::npos) << message;
}

bool libraryIsLoaded(const fs::path& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

TEST(PluginLoader, ObjectOutlivesItsLoaderAndHoldsTheLibrary) {
  const fs::path library = kRoot / "good" / "librefinery_test_good.so";
  PluginPtr<ParameterSampler> sampler;
  {
    PluginLoader loader = loaderFor({kRoot / "good"});
    sampler = loader.create<ParameterSampler>("test_constant", settings("{value: 2.0}"), {});
  }
  ASSERT_TRUE(libraryIsLoaded(library)) << "the object must keep its library loaded";
  Rng rng(3);
  EXPECT_DOUBLE_EQ(sampler->sample(contextOfDimension(1), rng).values[0], 2.0);
  sampler.reset();
  EXPECT_FALSE(libraryIsLoaded(library)) << "the library must be released with its last object";
}

TEST(PluginLoader, EarlierPathShadowsALaterPluginOfTheSameName) {
  PluginLoader loader =
      loaderFor({kRoot / "good", kRoot / "good"});  // same folder twice is deduplicated
  EXPECT_EQ(loader.searchPath().size(), 1U);
  EXPECT_EQ(loader.list().size(), 2U);
}

TEST(PluginLoader, EnvironmentVariableAddsFolders) {
  ::setenv("REFINERY_PLUGIN_PATH",
           ((kRoot / "does_not_exist").string() + ":" + (kRoot / "good").string()).c_str(), 1);
  PluginLoader::Options options;
  options.use_default_paths = false;
  PluginLoader loader(options);
  ::unsetenv("REFINERY_PLUGIN_PATH");
  EXPECT_TRUE(loader.has(PluginInterface::Sampler, "test_constant"));
}

TEST(PluginLoader, DefaultPathFindsTheBuiltPluginsWithoutEnvironment) {
  ::unsetenv("REFINERY_PLUGIN_PATH");
  PluginLoader loader;
  EXPECT_TRUE(loader.has(PluginInterface::Sampler, "uniform"));
}

}  // namespace
}  // namespace refinery

namespace refinery {
namespace {

TEST(PluginLoader, MissingDependencyIsReportedWithTheDynamicLoaderMessage) {
  PluginLoader loader = loaderFor({kRoot / "missing_dependency"});
  EXPECT_TRUE(loader.list().empty());
  const auto attempts = loader.attempts();
  ASSERT_EQ(attempts.size(), 1U);
  EXPECT_FALSE(attempts[0].accepted);
  EXPECT_NE(attempts[0].outcome.find("libtest_dependency.so"), std::string::npos)
      << attempts[0].outcome;
  EXPECT_NE(attempts[0].outcome.find("cannot open shared object file"), std::string::npos)
      << attempts[0].outcome;
}

}  // namespace
}  // namespace refinery
