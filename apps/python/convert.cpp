#include "convert.hpp"

#include <cmath>
#include <cstring>

#include "result_json.hpp"

namespace ladderflow::python {

namespace {

std::string type_name(const py::handle& object) { return py::str(py::type::handle_of(object).attr("__name__")); }

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

template <class T>
void copy_points(const py::array& array, PointCloud& cloud) {
  const auto n = static_cast<std::size_t>(array.shape(0));
  cloud.points.resize(n);
  const char* base = static_cast<const char*>(array.data());
  const py::ssize_t row = array.strides(0), column = array.strides(1);
  if (std::is_same_v<T, float> && row == 3 * static_cast<py::ssize_t>(sizeof(float)) && column == sizeof(float)) {
    // Eigen::Vector3f is three packed floats: the C-contiguous float32 case is one copy.
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    if (n) std::memcpy(static_cast<void*>(cloud.points.data()), base, n * sizeof(Eigen::Vector3f));
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const char* p = base + static_cast<py::ssize_t>(i) * row;
    for (int j = 0; j < 3; ++j) {
      T v;
      std::memcpy(&v, p + j * column, sizeof(T));  // strides need not keep T aligned
      cloud.points[i][j] = static_cast<float>(v);
    }
  }
}

py::object matrix_to_numpy(const nlohmann::json& rows) {
  if (rows.is_null()) return py::none();
  Eigen::Matrix4d matrix;
  try {
    matrix = matrix_from_json(rows);
  } catch (const nlohmann::json::exception&) {
    return json_to_python(rows);  // not a 4x4: left as the file has it
  }
  py::array_t<double> array({4, 4});
  auto view = array.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view(r, c) = matrix(r, c);
  return std::move(array);
}

py::object param_default(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> py::object {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          py::list list;
          for (double x : v) list.append(x);
          return std::move(list);
        } else {
          return py::cast(v);
        }
      },
      value);
}

py::list ports_to_python(const std::vector<PortSpec>& ports) {
  py::list list;
  for (const PortSpec& p : ports) {
    py::dict port;
    port["name"] = p.name;
    port["type"] = port_type_name(p.type);
    port["optional"] = p.optional;
    port["doc"] = p.doc;
    list.append(port);
  }
  return list;
}

}  // namespace

bool is_path(const py::handle& object) {
  return py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object) || py::hasattr(object, "__fspath__");
}

std::string path_text(const py::handle& object) {
  const py::object os = py::module_::import("os");
  return py::str(os.attr("fsdecode")(os.attr("fspath")(object)));
}

PointCloud cloud_from_array(const py::handle& object, const std::string& what) {
  const py::object numpy = py::module_::import("numpy");
  py::array array = numpy.attr("asarray")(object);
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw py::value_error(what + ": expected an (N, 3) array of x, y, z (metres, sensor frame), got shape " +
                          shape_text(array));
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(what + ": expected an (N, 3) array of float32 or float64, got dtype " +
                         std::string(py::str(array.dtype())));
  PointCloud cloud;
  if (py::isinstance<py::array_t<float>>(array)) {
    copy_points<float>(array, cloud);
  } else {
    // float64, and through it integers, float16, long double, a byte order
    // not the machine's: the same values, then rounded once to float.
    if (!py::isinstance<py::array_t<double>>(array)) array = numpy.attr("asarray")(array, numpy.attr("float64"));
    copy_points<double>(array, cloud);
  }
  return cloud;
}

py::array_t<float> array_from_cloud(const PointCloud& cloud) {
  py::array_t<float> array({static_cast<py::ssize_t>(cloud.size()), py::ssize_t{3}});
  if (cloud.size()) std::memcpy(array.mutable_data(), cloud.points.data(), cloud.size() * sizeof(Eigen::Vector3f));
  return array;
}

std::string param_text(const std::string& name, const py::handle& value) {
  const py::object numpy = py::module_::import("numpy");
  auto number = [&](const py::handle& v, bool in_list) -> std::string {
    if (py::isinstance<py::bool_>(v) || py::isinstance(v, numpy.attr("bool_"))) {
      if (in_list) throw py::type_error("parameter '" + name + "': a list holds numbers, not " + type_name(v));
      return py::cast<bool>(py::bool_(py::reinterpret_borrow<py::object>(v))) ? "true" : "false";
    }
    if (py::isinstance<py::int_>(v) || py::isinstance(v, numpy.attr("integer")))
      return py::str(py::int_(py::reinterpret_borrow<py::object>(v)));
    if (py::isinstance<py::float_>(v) || py::isinstance(v, numpy.attr("floating")))
      return py::repr(py::float_(py::reinterpret_borrow<py::object>(v)));
    return {};
  };
  if (py::isinstance<py::str>(value)) return py::cast<std::string>(value);
  if (is_path(value)) return path_text(value);
  if (std::string text = number(value, false); !text.empty()) return text;
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::array>(value)) {
    std::string text = "[";
    bool first = true;
    for (const py::handle item : value) {
      const std::string element = number(item, true);
      if (element.empty())
        throw py::type_error("parameter '" + name + "': a list holds numbers, not " + type_name(item));
      text += (first ? "" : ", ") + element;
      first = false;
    }
    return text + "]";
  }
  throw py::type_error("parameter '" + name + "': expected str, int, float, bool or a list of numbers, got " +
                       type_name(value));
}

ParamMap params_from_kwargs(const py::dict& kwargs) {
  ParamMap params;
  for (const auto& item : kwargs) {
    const std::string name = py::cast<std::string>(item.first);
    params[name] = param_text(name, item.second);
  }
  return params;
}

py::object json_to_python(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      const double v = json.get<double>();
      if (!std::isfinite(v)) return py::none();  // the file writes null
      return py::float_(v);
    }
    case nlohmann::json::value_t::string: return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : json) list.append(json_to_python(item));
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& item : json.items()) dict[py::str(item.key())] = json_to_python(item.value());
      return std::move(dict);
    }
    default: return py::none();  // binary, discarded: never in a result file
  }
}

py::object result_to_python(const nlohmann::json& json) {
  py::object object = json_to_python(json);
  if (!json.is_object()) return object;
  py::dict dict = object;
  auto pose = json.find("T_sensor_model");
  dict["T_sensor_model"] = pose == json.end() ? py::none() : matrix_to_numpy(*pose);
  auto passes = json.find("passes");
  if (passes != json.end() && passes->is_array()) {
    py::list list = dict["passes"];
    for (std::size_t i = 0; i < passes->size(); ++i) {
      const auto& pass = (*passes)[i];
      auto pass_pose = pass.find("T_sensor_model");
      if (pass.is_object() && pass_pose != pass.end())
        list[i].cast<py::dict>()["T_sensor_model"] = matrix_to_numpy(*pass_pose);
    }
  }
  return std::move(dict);
}

py::dict contract_to_python(const NodeType& type) {
  const Contract& c = type.contract;
  py::dict dict;
  dict["type"] = c.type_name;
  dict["doc"] = c.doc;
  dict["library"] = type.library_path;
  dict["inputs"] = ports_to_python(c.inputs);
  dict["outputs"] = ports_to_python(c.outputs);
  py::list params;
  for (const ParamSpec& p : c.params) {
    py::dict param;
    param["name"] = p.name;
    param["type"] = param_type_name(p.type);
    param["required"] = !p.default_value.has_value();
    param["default"] = p.default_value ? param_default(*p.default_value) : py::none();
    param["unit"] = p.unit;
    param["range"] = (p.min || p.max) ? py::make_tuple(p.min ? py::cast(*p.min) : py::none(),
                                                      p.max ? py::cast(*p.max) : py::none())
                                      : py::object(py::none());
    param["list_size"] = p.list_size;
    param["doc"] = p.doc;
    params.append(param);
  }
  dict["params"] = params;
  return dict;
}

}  // namespace ladderflow::python
