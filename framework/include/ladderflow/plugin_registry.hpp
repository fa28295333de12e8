// Finds node types in plugin libraries (Boost.DLL).
//
// Library files are named after the family of the node types they hold:
// `libladderflow_<family>[_<anything>].so`. To find `filters.voxel_grid` the
// registry opens, in search order, only the libraries of family `filters`
// until one provides the type, so a graph loads just the libraries it needs.
// Search order: the build's (or install's) plugin folder, then each folder
// of LADDERFLOW_PLUGIN_PATH, then each --plugin-path. The first library that
// provides a type wins. Nothing is searched relative to the working
// directory (a relative LADDERFLOW_PLUGIN_PATH entry is an error), and a
// library or folder that anyone but its owner and root may change is refused.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ladderflow/contract.hpp"
#include "ladderflow/export.hpp"
#include "ladderflow/node.hpp"

namespace boost {
namespace dll {
class shared_library;
}
}  // namespace boost

namespace ladderflow {

LADDERFLOW_API int framework_abi_version();

struct LADDERFLOW_API NodeType {
  Contract contract;
  Node* (*create)() = nullptr;
  std::string library_path;
  std::shared_ptr<boost::dll::shared_library> library;

  // The deleter holds the library, so the node's code outlives the node.
  std::shared_ptr<Node> instantiate() const;
};

class LADDERFLOW_API PluginRegistry {
 public:
  explicit PluginRegistry(std::vector<std::string> search_dirs);
  ~PluginRegistry();

  // The build's or install's own plugin folder, LADDERFLOW_PLUGIN_PATH, then
  // `extra_dirs` (the CLI's --plugin-path).
  static std::vector<std::string> default_search_dirs(const std::vector<std::string>& extra_dirs = {});

  // nullptr when no library provides the type. Throws UsageError when a
  // candidate library cannot be loaded, was built for another ABI, or it or
  // its folder is writable by others than its owner and root.
  const NodeType* find(const std::string& type_name);

  // Opens every library in the search folders (for `ladderflow plugins` and
  // for suggesting the nearest type name).
  std::vector<const NodeType*> load_all();

  const std::vector<std::string>& search_dirs() const { return search_dirs_; }
  std::vector<std::string> opened_libraries() const;

 private:
  std::vector<std::string> libraries_of_family(const std::string& family) const;
  void open(const std::string& library_path);

  std::vector<std::string> search_dirs_;
  std::set<std::string> opened_;
  std::vector<std::string> opened_in_order_;
  std::map<std::string, NodeType> types_;
};

}  // namespace ladderflow
