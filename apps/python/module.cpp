// The Python module `ladderflow` (docs/python.md): a graph loaded once and
// run on many scans, given as numpy arrays or files, from a robot's driver
// or a notebook. A thin layer over ladderflow::Session, so a result is the
// one `ladderflow run` writes, bit for bit.
//
//   g = ladderflow.Graph("graphs/ladder.yaml", model="my_ladder.stl")
//   r = g.run(scene=points)          # (N, 3) array, sensor frame
//   r["found"], r["T_sensor_model"]  # bool, (4, 4) float64 array
//
// The GIL is released while a graph runs (the session is Python-free: its
// node callback stays empty), and a mutex keeps one run at a time per graph.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <optional>

#include "convert.hpp"
#include "ladderflow/errors.hpp"
#include "ladderflow/single_node.hpp"

#ifndef LADDERFLOW_VERSION
#error "LADDERFLOW_VERSION is set by apps/python/CMakeLists.txt"
#endif

namespace ladderflow::python {

namespace {

std::vector<std::string> plugin_dirs(const py::object& plugin_path) {
  std::vector<std::string> dirs;
  if (plugin_path.is_none()) return dirs;
  if (is_path(plugin_path)) return {path_text(plugin_path)};
  for (const py::handle dir : plugin_path) dirs.push_back(path_text(dir));
  return dirs;
}

// A keyword argument the caller gives to the module rather than to the graph.
py::object take(py::dict& kwargs, const char* name) {
  if (!kwargs.contains(name)) return py::none();
  py::object value = kwargs[name];
  PyDict_DelItemString(kwargs.ptr(), name);
  return value;
}

// A scan of a run or a track: a file, or points in memory.
struct Scan {
  std::optional<PointCloud> cloud;
  ParamMap params;
};

Scan scan_of(const py::object& scene, const py::dict& kwargs) {
  Scan scan;
  scan.params = params_from_kwargs(kwargs);
  if (scene.is_none()) return scan;  // the scene the graph was loaded with
  if (is_path(scene)) scan.params["scene"] = path_text(scene);
  else scan.cloud = cloud_from_array(scene, "scene");
  return scan;
}

class Graph {
 public:
  Graph(const py::object& path, py::dict kwargs) {
    const py::object threads = take(kwargs, "threads");
    const py::object plugin_path = take(kwargs, "plugin_path");
    const std::string file = path_text(path);
    SessionOptions options;
    options.plugin_dirs = plugin_dirs(plugin_path);
    options.threads = threads.is_none() ? 0 : py::cast<int>(threads);
    if (options.threads < 0) throw py::value_error("threads: expected 0 (all cores) or more, got " + std::to_string(options.threads));
    ParamMap params = params_from_kwargs(kwargs);
    py::gil_scoped_release release;
    session_ = std::make_unique<Session>(file, std::move(params), std::move(options));
    loaded_params_ = session_->graph().params;
  }

  py::object run(const py::object& scene, const py::dict& kwargs) {
    Scan scan = scan_of(scene, kwargs);
    return result_to_python(execute(std::move(scan), false));
  }

  py::object track_scan(const py::object& scene, const py::dict& kwargs) {
    Scan scan = scan_of(scene, kwargs);
    return result_to_python(execute(std::move(scan), true));
  }

  void reset_track() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    session_->reset_track();
  }

  bool has_prior() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return session_->has_prior();
  }

  const std::map<std::string, std::string>& graph_params() const { return loaded_params_; }
  std::string file() const { return session_->definition().file; }
  std::string name() const { return session_->definition().name; }
  int threads() const { return session_->options().threads; }
  void set_threads(int threads) {
    if (threads < 0) throw py::value_error("threads: expected 0 (all cores) or more, got " + std::to_string(threads));
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    session_->set_threads(threads);
  }

 private:
  nlohmann::json execute(Scan scan, bool tracking) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    if (scan.cloud) {
      return tracking ? session_->track_cloud(std::move(*scan.cloud), scan.params).json
                      : session_->run_cloud(std::move(*scan.cloud), scan.params).json;
    }
    return tracking ? session_->track(scan.params).json : session_->run(scan.params).json;
  }

  std::unique_ptr<Session> session_;
  std::map<std::string, std::string> loaded_params_;
  std::mutex mutex_;
};

// g.track(scans): one result per scan, as each is done.
class TrackIterator {
 public:
  TrackIterator(py::object graph, py::iterator scans, py::dict kwargs)
      : graph_(std::move(graph)), scans_(std::move(scans)), kwargs_(std::move(kwargs)) {}

  py::object next() {
    PyObject* item = PyIter_Next(scans_.ptr());
    if (!item) {
      if (PyErr_Occurred()) throw py::error_already_set();
      throw py::stop_iteration();
    }
    const py::object scan = py::reinterpret_steal<py::object>(item);
    return graph_.cast<Graph&>().track_scan(scan, kwargs_);
  }

 private:
  py::object graph_;  // kept alive while the iterator is
  py::object scans_;
  py::dict kwargs_;
};

py::list plugins(const py::object& plugin_path) {
  const std::vector<std::string> dirs = plugin_dirs(plugin_path);
  PluginRegistry registry(PluginRegistry::default_search_dirs(dirs));
  std::vector<const NodeType*> types;
  {
    py::gil_scoped_release release;
    types = registry.load_all();
  }
  std::sort(types.begin(), types.end(),
            [](const NodeType* a, const NodeType* b) { return a->contract.type_name < b->contract.type_name; });
  py::list list;
  for (const NodeType* type : types) list.append(contract_to_python(*type));
  return list;
}

py::array_t<float> read_cloud(const py::object& path, const py::object& plugin_path) {
  const std::string file = path_text(path);
  const std::vector<std::string> dirs = plugin_dirs(plugin_path);
  PointCloud cloud;
  {
    py::gil_scoped_release release;
    PluginRegistry registry(PluginRegistry::default_search_dirs(dirs));
    Params params;
    params.set("path", file);
    try {
      auto outputs = run_single_node(registry, "io.read_cloud", params);
      cloud = outputs.at("out").get<PointCloud>();
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      // The reader's own exception, turned into ours while its library is
      // loaded (its message begins with the file's path).
      throw RunError(e.what());
    }
  }
  return array_from_cloud(cloud);
}

}  // namespace
}  // namespace ladderflow::python

using namespace ladderflow;
using namespace ladderflow::python;

PYBIND11_MODULE(ladderflow, m) {
  m.doc() =
      "ladderflow: point-cloud dataflow graphs and the ladder detector (docs/python.md).\n\n"
      "  g = ladderflow.Graph('graphs/ladder.yaml', model='my_ladder.stl')\n"
      "  r = g.run(scene=points)   # (N, 3) array in the sensor frame, or a PCD/PLY path\n"
      "  r['found'], r['T_sensor_model']";
  m.attr("__version__") = LADDERFLOW_VERSION;

  // The C++ hierarchy, so `except ladderflow.UsageError` also catches a
  // graph error, as exit status 2 covers both. The classes live as long as
  // the interpreter: their handles are kept without a destructor to run
  // after it has gone.
  auto define = [&m](const char* name, py::handle base, const char* doc) {
    py::exception<Error> type(m, name, base);
    type.attr("__doc__") = doc;
    return type.release();
  };
  static const py::handle error = define("Error", PyExc_Exception, "A ladderflow error; `exit_status` is what the CLI would exit with.");
  static const py::handle usage_error =
      define("UsageError", error, "A bad argument, parameter or file, or a plugin refused: nothing ran (exit status 2).");
  static const py::handle graph_error =
      define("GraphError", usage_error,
             "A graph that does not load or validate: str() gives each problem as `file:line:column: node 'id': "
             "message`, as the CLI prints it; `diagnostics` the same as (file, line, column, node, message) tuples.");
  static const py::handle run_error =
      define("RunError", error, "A failure while running: an unreadable cloud, a node's error (exit status 1).");
  py::register_exception_translator([](std::exception_ptr failure) {
    auto raise = [](py::handle type, const Error& e, py::object diagnostics = py::none()) {
      py::object instance = type(e.what());
      instance.attr("exit_status") = e.exit_status();
      if (!diagnostics.is_none()) instance.attr("diagnostics") = diagnostics;
      PyErr_SetObject(type.ptr(), instance.ptr());
    };
    try {
      if (failure) std::rethrow_exception(failure);
    } catch (const GraphError& e) {
      py::list diagnostics;
      for (const Diagnostic& d : e.diagnostics())
        diagnostics.append(py::make_tuple(d.where.file, d.where.line, d.where.column, d.node, d.message));
      raise(graph_error, e, diagnostics);
    } catch (const UsageError& e) {
      raise(usage_error, e);
    } catch (const RunError& e) {
      raise(run_error, e);
    } catch (const Error& e) {
      raise(error, e);
    }
  });

  py::class_<Graph>(m, "Graph",
                    "A graph loaded, validated and configured once, then run on many scans.\n\n"
                    "Graph(path, *, threads=0, plugin_path=None, **params): `params` set graph-level parameters "
                    "(model='my_ladder.stl', seed=3, gravity=[0, 0, -1]); threads=0 uses all cores (results do "
                    "not depend on it); plugin_path adds plugin folders. Raises GraphError (file:line:column) or "
                    "UsageError.")
      .def(py::init([](const py::object& path, const py::kwargs& kwargs) {
             return std::make_unique<Graph>(path, py::dict(kwargs));  // a copy: threads and plugin_path are taken out
           }),
           py::arg("path"))
      .def(
          "run",
          [](Graph& g, const py::object& scene, const py::kwargs& kwargs) { return g.run(scene, kwargs); },
          py::arg("scene") = py::none(),
          "run(scene=None, **params) -> dict\n\n"
          "One scan from scratch. `scene`: an (N, 3) array of x, y, z in the sensor frame (float32 or float64, "
          "rows with a NaN dropped), or a PCD/PLY path; None runs the graph's own scene. `params` override "
          "graph-level parameters for this run. Returns the result file's fields, with T_sensor_model a (4, 4) "
          "float64 array (None without a pose). Raises RunError, GraphError (a bad parameter value), "
          "ValueError/TypeError (a bad array).")
      .def(
          "track",
          [](py::object self, const py::object& scans, const py::kwargs& kwargs) {
            return TrackIterator(std::move(self), py::iter(scans), py::dict(kwargs));
          },
          py::arg("scans"),
          "track(scans, **params) -> iterator of dicts\n\n"
          "The scans of a sequence in order (arrays or paths), each with the last confirmed pose as its prior; "
          "each result has `track`: prior, confirmed, redetected, prior_for_next, ms. Lazy: a scan is run when "
          "its result is asked for. The prior is kept in the Graph across calls until reset_track().")
      .def(
          "track_scan",
          [](Graph& g, const py::object& scene, const py::kwargs& kwargs) { return g.track_scan(scene, kwargs); },
          py::arg("scene") = py::none(),
          "track_scan(scene=None, **params) -> dict\n\nThe next scan of a sequence (as track(), one at a time: a "
          "driver's callback).")
      .def("reset_track", &Graph::reset_track, "Forgets the prior: the next tracked scan is detected from scratch.")
      .def_property_readonly("has_prior", &Graph::has_prior, "Whether the next tracked scan starts from a prior.")
      .def_property_readonly("graph_params", &Graph::graph_params,
                             "The graph-level parameters as loaded (defaults and the constructor's), as text.")
      .def_property_readonly("file", &Graph::file, "The graph file's path.")
      .def_property_readonly("name", &Graph::name, "The graph's name (its `graph:` key).")
      .def_property("threads", &Graph::threads, &Graph::set_threads, "Worker threads; 0: all cores.")
      .def("__repr__", [](const Graph& g) { return "<ladderflow.Graph '" + g.name() + "' from " + g.file() + ">"; });

  py::class_<TrackIterator>(m, "_TrackIterator")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &TrackIterator::next);

  m.def("plugins", &plugins, py::arg("plugin_path") = py::none(),
        "plugins(plugin_path=None) -> list of dicts\n\n"
        "Every node type found, sorted: type, doc, library, inputs and outputs (name, type, optional, doc), params "
        "(name, type, required, default, unit, range as (min, max) with None for an open end or None, list_size, "
        "doc).");
  m.def("read_cloud", &read_cloud, py::arg("path"), py::arg("plugin_path") = py::none(),
        "read_cloud(path) -> (N, 3) float32 array\n\n"
        "A PCD or PLY file read by io.read_cloud (points with a NaN dropped). Raises RunError naming the file.");
}
