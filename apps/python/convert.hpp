// Between Python objects and the session's types: scans (numpy arrays),
// graph parameters (keyword arguments), result files (JSON) and node
// contracts. Every function here needs the GIL.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/types.hpp"
#include "session.hpp"

namespace ladderflow::python {

namespace py = pybind11;

// True for a str, bytes or os.PathLike: a file to read, not points.
bool is_path(const py::handle& object);
// os.fspath as text.
std::string path_text(const py::handle& object);

// An (N, 3) array (or anything numpy.asarray makes one of) of x, y, z in
// metres. float32 is taken as it is, float64 and integers are rounded once
// to float, as io.read_cloud reads a file. Raises ValueError for another
// shape and TypeError for a non-numeric dtype. `what` names the argument.
PointCloud cloud_from_array(const py::handle& object, const std::string& what);
py::array_t<float> array_from_cloud(const PointCloud& cloud);

// A graph parameter's value as the text `--param NAME=VALUE` would give:
// str and os.PathLike as they are, bool as true/false, int, float (the
// shortest text that reads back the same), and a list or tuple of numbers
// as "[x, y, z]". Raises TypeError otherwise.
std::string param_text(const std::string& name, const py::handle& value);
// Every keyword argument, through param_text.
ParamMap params_from_kwargs(const py::dict& kwargs);

// The result file as Python objects: objects to dicts, arrays to lists,
// and `T_sensor_model` (at the top, always there, None without a pose, and
// in each pass) to a (4, 4) float64 array.
py::object result_to_python(const nlohmann::json& json);
// JSON to Python objects, recursively (a non-finite number, which the
// result file writes as null, to None).
py::object json_to_python(const nlohmann::json& json);

// A node type's contract: type, doc, library, inputs, outputs, params.
py::dict contract_to_python(const NodeType& type);

}  // namespace ladderflow::python
