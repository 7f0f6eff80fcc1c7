#include "refinery/plugin_loader.h"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include <boost/dll/library_info.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/version.h"

namespace refinery {

namespace fs = std::filesystem;

PluginFactoryBase::~PluginFactoryBase() = default;

const char* toString(PluginInterface interface) {
  switch (interface) {
    case PluginInterface::TaskPlanner: return "task_planner";
    case PluginInterface::MotionPlanner: return "motion_planner";
    case PluginInterface::CollisionWorld: return "collision_world";
    case PluginInterface::Sampler: return "sampler";
    case PluginInterface::Domain: return "domain";
  }
  return "unknown";
}

struct PluginLoader::Found {
  PluginInfo info;
  const PluginFactoryBase* factory = nullptr;
  /// What must stay alive while an object of the factory lives: its shared library, or
  /// for an in-process factory the factory itself.
  std::shared_ptr<const void> library;
  bool in_process = false;
};

namespace {

std::vector<fs::path> splitPathList(const std::string& text) {
  std::vector<fs::path> paths;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ':')) {
    if (!item.empty()) paths.emplace_back(item);
  }
  return paths;
}

std::vector<fs::path> defaultPluginDirs() {
  std::vector<fs::path> dirs;
  // Beside the core library: <libdir>/refinery/plugins, valid in the build tree and in any
  // (relocated) install prefix alike.
  boost::system::error_code ec;
  const auto core_location = boost::dll::this_line_location(ec);
  if (!ec) dirs.push_back(fs::path(core_location.parent_path().string()) / "refinery" / "plugins");
  const auto program = boost::dll::program_location(ec);
  if (!ec) {
    dirs.push_back(fs::path(program.parent_path().string()) / ".." / REFINERY_PLUGIN_SUBDIR);
  }
  // The prefix configured at build time, for a library copied away from its plugins. The
  // build tree is deliberately not compiled in: it is covered by the folder beside the core
  // library, and an installed library must not point back into a build tree.
  dirs.emplace_back(REFINERY_INSTALL_PLUGIN_DIR);
  return dirs;
}

bool looksLikeSharedLibrary(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.size() > 3 &&
         (name.compare(name.size() - 3, 3, ".so") == 0 || name.find(".so.") != std::string::npos);
}

std::string describeFound(const std::vector<PluginInfo>& plugins) {
  std::string out;
  for (const auto& info : plugins) {
    out +=
        (out.empty() ? "" : ", ") + std::string(toString(info.interface)) + " '" + info.name + "'";
  }
  return out;
}

}  // namespace

PluginLoader::PluginLoader() : PluginLoader(Options{}) {}

PluginLoader::PluginLoader(Options options) {
  std::vector<fs::path> candidates = options.paths;
  if (options.use_environment) {
    if (const char* env = std::getenv("REFINERY_PLUGIN_PATH")) {
      for (auto& dir : splitPathList(env)) candidates.push_back(std::move(dir));
    }
  }
  if (options.use_default_paths) {
    for (auto& dir : defaultPluginDirs()) candidates.push_back(std::move(dir));
  }
  std::set<fs::path> seen;
  for (const auto& dir : candidates) {
    std::error_code ec;
    fs::path normal = fs::weakly_canonical(dir, ec);
    if (ec) normal = dir.lexically_normal();
    if (seen.insert(normal).second) search_path_.push_back(normal);
  }
}

PluginLoader::~PluginLoader() = default;

void PluginLoader::scan() {
  if (scanned_) return;
  scanned_ = true;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_regular_file(ec) && looksLikeSharedLibrary(entry.path())) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());  // deterministic order within a folder
    for (const auto& file : files) {
      LoadAttempt attempt{file, false, ""};
      std::shared_ptr<boost::dll::shared_library> library;
      try {
        library = std::make_shared<boost::dll::shared_library>(boost::dll::fs::path(file.string()),
                                                               boost::dll::load_mode::rtld_lazy);
      } catch (const std::exception& e) {
        attempt.outcome = std::string("cannot be loaded: ") + e.what();
        attempts_.push_back(attempt);
        continue;
      }
      if (!library->has(REFINERY_PLUGIN_ABI_SYMBOL)) {
        attempt.outcome = "not a Refinery plugin (no " REFINERY_PLUGIN_ABI_SYMBOL
                          " symbol; build it with refinery_add_plugin())";
        attempts_.push_back(attempt);
        continue;
      }
      const std::uint32_t abi = library->get<const std::uint32_t>(REFINERY_PLUGIN_ABI_SYMBOL);
      if (abi != REFINERY_PLUGIN_ABI_VERSION) {
        attempt.outcome = "refused: built for plugin ABI version " + std::to_string(abi) +
                          ", this Refinery uses ABI version " +
                          std::to_string(REFINERY_PLUGIN_ABI_VERSION) + " (rebuild the plugin)";
        attempts_.push_back(attempt);
        continue;
      }
      std::vector<std::string> symbols;
      try {
        boost::dll::library_info info(boost::dll::fs::path(file.string()));
        symbols = info.symbols(BOOST_PP_STRINGIZE(REFINERY_PLUGIN_SECTION));
      } catch (const std::exception& e) {
        attempt.outcome = std::string("cannot read its registrations: ") + e.what();
        attempts_.push_back(attempt);
        continue;
      }
      std::vector<PluginInfo> accepted;
      std::vector<std::string> shadowed;
      for (const auto& symbol : symbols) {
        const PluginEntry* entry = nullptr;
        try {
          entry = &library->get_alias<const PluginEntry&()>(symbol)();
        } catch (const std::exception& e) {
          attempt.outcome += "registration '" + symbol + "' unreadable: " + e.what() + "; ";
          continue;
        }
        if (entry->factory == nullptr || entry->name == nullptr) continue;
        const bool duplicate = std::any_of(found_.begin(), found_.end(), [&](const Found& f) {
          return f.info.interface == entry->interface && f.info.name == entry->name;
        });
        PluginInfo info{entry->name, entry->interface, file, abi, entry->factory->description()};
        if (duplicate) {
          shadowed.push_back(info.name);
          continue;
        }
        found_.push_back(Found{info, entry->factory, library});
        accepted.push_back(info);
      }
      if (accepted.empty() && shadowed.empty()) {
        attempt.outcome +=
            "a Refinery plugin library with no registrations (missing "
            "REFINERY_REGISTER_* macro?)";
      } else {
        attempt.accepted = !accepted.empty();
        attempt.outcome +=
            std::to_string(accepted.size()) + " plugin(s): " + describeFound(accepted);
        if (!shadowed.empty()) {
          attempt.outcome += "; shadowed by an earlier library:";
          for (const auto& name : shadowed) attempt.outcome += " " + name;
        }
      }
      attempts_.push_back(attempt);
    }
  }
}

std::vector<PluginInfo> PluginLoader::list() {
  scan();
  std::vector<PluginInfo> out;
  out.reserve(found_.size());
  for (const auto& found : found_) {
    // An in-process factory added after the scan shadows a library's plugin of its name.
    const bool shadowed = std::any_of(out.begin(), out.end(), [&](const PluginInfo& earlier) {
      return earlier.interface == found.info.interface && earlier.name == found.info.name;
    });
    if (!shadowed) out.push_back(found.info);
  }
  return out;
}

void PluginLoader::addFactory(PluginInterface interface, const std::string& plugin_name,
                              std::shared_ptr<const PluginFactoryBase> factory,
                              const std::string& origin, const std::string& description) {
  if (!factory) throw PluginError("addFactory('" + plugin_name + "'): no factory");
  Found entry;
  entry.info = PluginInfo{plugin_name, interface, fs::path(origin), REFINERY_PLUGIN_ABI_VERSION,
                          description.empty() ? factory->description() : description};
  entry.factory = factory.get();
  entry.library = std::move(factory);
  entry.in_process = true;
  found_.erase(std::remove_if(found_.begin(), found_.end(),
                              [&](const Found& f) {
                                return f.in_process && f.info.interface == interface &&
                                       f.info.name == plugin_name;
                              }),
               found_.end());
  // In-process factories stay in front, in the order they were added.
  const auto first_library =
      std::find_if(found_.begin(), found_.end(), [](const Found& f) { return !f.in_process; });
  found_.insert(first_library, std::move(entry));
}

std::vector<LoadAttempt> PluginLoader::attempts() {
  scan();
  return attempts_;
}

bool PluginLoader::has(PluginInterface interface, const std::string& plugin_name) {
  scan();
  return std::any_of(found_.begin(), found_.end(), [&](const Found& f) {
    return f.info.interface == interface && f.info.name == plugin_name;
  });
}

PluginLoader::Created PluginLoader::createErased(PluginInterface interface,
                                                 const std::string& plugin_name,
                                                 const YAML::Node& config,
                                                 const PluginContext& context, Maker make) {
  scan();
  const auto it = std::find_if(found_.begin(), found_.end(), [&](const Found& f) {
    return f.info.interface == interface && f.info.name == plugin_name;
  });
  // Every message names the config (file:line of the plugin's entry) when there is one.
  std::string where = context.config_file.empty()
                          ? std::string()
                          : nodeLocation(context.config_file, config) + ": ";
  if (!context.key_path.empty()) where += context.key_path + ": ";
  if (it == found_.end()) {
    std::string known;
    for (const auto& f : found_) {
      if (f.info.interface == interface) known += (known.empty() ? "" : ", ") + f.info.name;
    }
    std::string tried;
    for (const auto& dir : search_path_) {
      std::error_code ec;
      tried += (tried.empty() ? "" : "; ") + dir.string() +
               (fs::is_directory(dir, ec) ? "" : " (no such folder)");
    }
    std::string libraries;
    for (const auto& attempt : attempts_) {
      libraries += (libraries.empty() ? "" : "; ") + attempt.path.filename().string() + " (" +
                   attempt.outcome + ")";
    }
    throw PluginError(where + "no " + std::string(toString(interface)) + " plugin named '" +
                      plugin_name + "' (known: " + (known.empty() ? "none" : known) +
                      "); paths tried: " + tried +
                      "; libraries tried: " + (libraries.empty() ? "none" : libraries) +
                      "; add a folder with plugin_paths in the config or REFINERY_PLUGIN_PATH");
  }
  const std::string library_name = it->info.library.filename().string();
  void* object = nullptr;
  try {
    object = make(*it->factory, plugin_name, config, context);
  } catch (const Error&) {
    throw;  // already a core error, with its own location
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        (context.config_file.empty() ? nodeLocation(context.config_file, config) + ": " : "") +
        where + e.what());
  } catch (const std::exception& e) {
    throw PluginError(where + "plugin '" + plugin_name + "' (" + library_name +
                      ") failed to create its object: " + e.what());
  } catch (...) {
    throw PluginError(where + "plugin '" + plugin_name + "' (" + library_name +
                      ") failed to create its object with an unknown exception");
  }
  if (object == nullptr) {
    throw PluginError(where + "plugin '" + plugin_name + "' (" + library_name +
                      ") returned no object");
  }
  return Created{object, it->library};
}

}  // namespace refinery
