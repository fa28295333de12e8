#include "ladderflow/value.hpp"

#include <array>
#include <utility>

namespace ladderflow {

namespace {
struct PortTypeEntry {
  PortType type;
  const char* name;
};
// Stable names: graphs, error messages and `ladderflow plugins` use them.
constexpr std::array<PortTypeEntry, 11> kPortTypes{{
    {PortType::Cloud, "cloud"},
    {PortType::CloudNormals, "cloud_normals"},
    {PortType::Indices, "indices"},
    {PortType::Pose, "pose"},
    {PortType::Box, "box"},
    {PortType::Keypoints, "keypoints"},
    {PortType::Model, "model"},
    {PortType::Scalar, "scalar"},
    {PortType::Integer, "integer"},
    {PortType::String, "string"},
    {PortType::Boolean, "boolean"},
}};
}  // namespace

const char* port_type_name(PortType type) {
  for (const auto& entry : kPortTypes)
    if (entry.type == type) return entry.name;
  return "unknown";
}

std::optional<PortType> port_type_from_name(std::string_view name) {
  for (const auto& entry : kPortTypes)
    if (name == entry.name) return entry.type;
  return std::nullopt;
}

const std::vector<PortType>& all_port_types() {
  static const std::vector<PortType> types = [] {
    std::vector<PortType> all;
    for (const auto& entry : kPortTypes) all.push_back(entry.type);
    return all;
  }();
  return types;
}

bool port_type_accepts(PortType expected, PortType given) {
  if (expected == given) return true;
  return expected == PortType::Cloud && given == PortType::CloudNormals;
}

std::size_t Value::point_count() const {
  if (empty()) return 0;
  switch (type_) {
    case PortType::Cloud:
    case PortType::CloudNormals:
      return static_cast<const PointCloud*>(data_.get())->size();
    case PortType::Keypoints:
      return static_cast<const KeypointSet*>(data_.get())->size();
    case PortType::Model:
      return static_cast<const Model*>(data_.get())->cloud.size();
    case PortType::Indices:
      return static_cast<const Indices*>(data_.get())->values.size();
    default:
      return 0;
  }
}

void Value::throw_type_mismatch(PortType wanted) const {
  if (empty()) throw std::logic_error(std::string("no value where '") + port_type_name(wanted) + "' was expected");
  throw std::logic_error(std::string("value of type '") + port_type_name(type_) + "' read as '" +
                         port_type_name(wanted) + "'");
}

Value Value::cloud_with_normals(PointCloud cloud) {
  if (cloud.normals.size() != cloud.points.size())
    throw std::logic_error("cloud has " + std::to_string(cloud.normals.size()) + " normals for " +
                           std::to_string(cloud.points.size()) + " points");
  return Value(PortType::CloudNormals, std::make_shared<const PointCloud>(std::move(cloud)));
}

template <class T>
Value Value::of(T payload) {
  PortType type = PortTypeOf<T>::value;
  if constexpr (std::is_same_v<T, PointCloud>) {
    if (!payload.normals.empty() && payload.normals.size() != payload.points.size())
      throw std::logic_error("cloud has " + std::to_string(payload.normals.size()) + " normals for " +
                             std::to_string(payload.points.size()) + " points");
    if (payload.has_normals()) type = PortType::CloudNormals;
  }
  return Value(type, std::make_shared<const T>(std::move(payload)));
}

template LADDERFLOW_API Value Value::of<PointCloud>(PointCloud);
template LADDERFLOW_API Value Value::of<Indices>(Indices);
template LADDERFLOW_API Value Value::of<Pose>(Pose);
template LADDERFLOW_API Value Value::of<OrientedBox>(OrientedBox);
template LADDERFLOW_API Value Value::of<KeypointSet>(KeypointSet);
template LADDERFLOW_API Value Value::of<Model>(Model);
template LADDERFLOW_API Value Value::of<double>(double);
template LADDERFLOW_API Value Value::of<std::int64_t>(std::int64_t);
template LADDERFLOW_API Value Value::of<std::string>(std::string);
template LADDERFLOW_API Value Value::of<bool>(bool);

}  // namespace ladderflow
