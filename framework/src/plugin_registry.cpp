#include "ladderflow/plugin_registry.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "ladderflow/errors.hpp"
#include "ladderflow/plugin.hpp"

namespace fs = std::filesystem;

namespace ladderflow {

int framework_abi_version() { return LADDERFLOW_ABI_VERSION; }

std::shared_ptr<Node> NodeType::instantiate() const {
  auto keep_loaded = library;
  return std::shared_ptr<Node>(create(), [keep_loaded](Node* node) { delete node; });
}

namespace {

// Why a plugin file or folder may not be trusted: code loaded from it runs
// with our rights, so nobody but its owner and root may be able to change
// it (the rule the dynamic loader applies to setuid programs). Empty when
// it is safe.
std::string untrusted_because(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return "";  // missing: the loader says so
  if (info.st_uid != 0 && info.st_uid != ::geteuid())
    return "it is owned by another user (uid " + std::to_string(info.st_uid) + ")";
  if (info.st_mode & S_IWOTH) return "anyone may write to it";
  if (info.st_mode & S_IWGRP) return "its group may write to it";
  return "";
}

// Whether a plugin may bind its symbols in its own dependencies before the
// program's (RTLD_DEEPBIND). PCL's libraries, which most plugins link, hold
// some 200 000 symbol references, all resolved when they are loaded (they
// are linked with -z now); without it the loader looks each one up in
// every library of the program first (the CLI links cairo, X11, fontconfig
// ...): a third of `ladderflow validate`'s time. Safe only where nothing
// interposes: a preloaded library, a sanitizer's runtime or an allocator
// the program links (jemalloc, tcmalloc) would no longer be seen by the
// plugins, which would then free with glibc what the program allocated
// with another malloc (and ASan refuses such a dlopen).
bool may_bind_deeply() {
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && *preload) return false;
  std::ifstream system_preload("/etc/ld.so.preload");
  if (system_preload && system_preload.peek() != std::ifstream::traits_type::eof()) return false;
  void* libc = ::dlopen("libc.so.6", RTLD_LAZY | RTLD_NOLOAD);
  void* libstdcxx = ::dlopen("libstdc++.so.6", RTLD_LAZY | RTLD_NOLOAD);
  bool own = libc && libstdcxx;
  for (const char* name : {"malloc", "free", "calloc", "realloc"})
    own = own && ::dlsym(RTLD_DEFAULT, name) == ::dlsym(libc, name);
  for (const char* name : {"_Znwm", "_ZdlPv", "_Znam", "_ZdaPv"})  // operator new, delete, new[], delete[]
    own = own && ::dlsym(RTLD_DEFAULT, name) == ::dlsym(libstdcxx, name);
  if (libc) ::dlclose(libc);
  if (libstdcxx) ::dlclose(libstdcxx);
  return own;
}

}  // namespace

// Folders are made absolute once, here: a relative --plugin-path means the
// folder where the command was given, not wherever the program is later.
PluginRegistry::PluginRegistry(std::vector<std::string> search_dirs) {
  for (const auto& dir : search_dirs) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(dir, ec);
    search_dirs_.push_back(ec ? dir : absolute.lexically_normal().string());
  }
}

// Node types hold their library; the registry must drop them before the
// libraries can close, which std::map's destruction does.
PluginRegistry::~PluginRegistry() = default;

std::vector<std::string> PluginRegistry::default_search_dirs(const std::vector<std::string>& extra_dirs) {
  std::vector<std::string> dirs;
  // The plugin folder sits beside the framework library in the build tree
  // and in an install: <libdir>/ladderflow/plugins.
  const fs::path framework_dir = fs::weakly_canonical(boost::dll::this_line_location().parent_path().string());
  dirs.push_back((framework_dir / "ladderflow" / "plugins").string());
  if (const char* env = std::getenv("LADDERFLOW_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      const std::string dir = list.substr(start, end - start);
      // An empty or relative entry would load whatever plugin lies in the
      // working directory of each run.
      if (!dir.empty() && !fs::path(dir).is_absolute())
        throw UsageError("LADDERFLOW_PLUGIN_PATH: '" + dir +
                         "' is a relative folder; plugins are never searched relative to the working directory, "
                         "give its absolute path");
      if (!dir.empty()) dirs.push_back(dir);
      start = end + 1;
    }
  }
  dirs.insert(dirs.end(), extra_dirs.begin(), extra_dirs.end());
  return dirs;
}

std::vector<std::string> PluginRegistry::libraries_of_family(const std::string& family) const {
  std::vector<std::string> libraries;
  for (const auto& dir : search_dirs_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> in_dir;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".so") continue;
      const std::string stem = entry.path().stem().string();
      const std::string prefix = "libladderflow_";
      if (stem.rfind(prefix, 0) != 0) continue;
      const std::string rest = stem.substr(prefix.size());
      if (family.empty() || rest == family || rest.rfind(family + "_", 0) == 0)
        in_dir.push_back(entry.path().string());
    }
    // Directory order is arbitrary; sorted order keeps "first wins" stable.
    std::sort(in_dir.begin(), in_dir.end());
    libraries.insert(libraries.end(), in_dir.begin(), in_dir.end());
  }
  return libraries;
}

void PluginRegistry::open(const std::string& library_path) {
  if (!opened_.insert(library_path).second) return;
  const std::string folder = fs::path(library_path).parent_path().string();
  for (const std::string& path : {folder, library_path}) {
    const std::string why = untrusted_because(path);
    if (!why.empty())
      throw UsageError(path + ": plugin " + (path == folder ? "folder" : "library") + " refused: " + why +
                       " (a plugin runs as ladderflow; only its owner or root may be able to change it: chmod go-w)");
  }
  auto library = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  static const bool deep = may_bind_deeply();
  auto mode = boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local;
  if (deep) mode = mode | boost::dll::load_mode::rtld_deepbind;
  library->load(library_path, mode, ec);
  if (ec) throw UsageError(library_path + ": cannot load plugin library: " + ec.message());
  if (!library->has("ladderflow_abi_version") || !library->has("ladderflow_node_factories"))
    throw UsageError(library_path + ": not a ladderflow plugin library (no ladderflow_abi_version symbol)");
  // Read the version before calling anything else in the library.
  const int abi = library->get_alias<const int>("ladderflow_abi_version");
  if (abi != framework_abi_version())
    throw UsageError(library_path + ": plugin library was built for ladderflow ABI version " +
                     std::to_string(abi) + ", but this ladderflow has ABI version " +
                     std::to_string(framework_abi_version()) + "; rebuild the plugin against it");
  auto factories_fn = library->get_alias<const std::vector<NodeFactory>*()>("ladderflow_node_factories");
  const std::vector<NodeFactory>* factories = factories_fn();
  opened_in_order_.push_back(library_path);
  for (const NodeFactory& factory : *factories) {
    NodeType type{factory.contract(), factory.create, library_path, library};
    const std::string name = type.contract.type_name;
    types_.emplace(name, std::move(type));  // first library wins
  }
}

const NodeType* PluginRegistry::find(const std::string& type_name) {
  auto it = types_.find(type_name);
  if (it != types_.end()) return &it->second;
  const std::string family = type_name.substr(0, type_name.find('.'));
  if (family.empty() || family == type_name) return nullptr;
  for (const auto& library : libraries_of_family(family)) {
    if (opened_.count(library)) continue;
    open(library);
    it = types_.find(type_name);
    if (it != types_.end()) return &it->second;
  }
  return nullptr;
}

std::vector<const NodeType*> PluginRegistry::load_all() {
  for (const auto& library : libraries_of_family("")) open(library);
  std::vector<const NodeType*> all;
  for (const auto& entry : types_) all.push_back(&entry.second);
  return all;
}

std::vector<std::string> PluginRegistry::opened_libraries() const { return opened_in_order_; }

}  // namespace ladderflow
