// Port types and the values that travel on edges.
//
// The set of port types is closed and known to the core; each has a stable
// name used in YAML, in error messages and by `ladderflow plugins`. Types are
// never compared through RTTI across libraries.
//
// A Value is a shared pointer to a const payload. Values are created only
// through Value::of, whose instantiations live in the framework library, so
// the shared_ptr control block (and its deleter) belongs to the core and a
// value may outlive the plugin that produced it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ladderflow/export.hpp"
#include "ladderflow/types.hpp"

namespace ladderflow {

enum class PortType {
  Cloud,         // "cloud": PointCloud (points; normals optional)
  CloudNormals,  // "cloud_normals": PointCloud with one normal per point
  Indices,       // "indices"
  Pose,          // "pose"
  Box,           // "box": OrientedBox
  Keypoints,     // "keypoints": KeypointSet
  Model,         // "model": Model (points with normals, symmetries)
  Scalar,        // "scalar": double
  Integer,       // "integer": std::int64_t
  String,        // "string"
  Boolean,       // "boolean"
};

LADDERFLOW_API const char* port_type_name(PortType type);
LADDERFLOW_API std::optional<PortType> port_type_from_name(std::string_view name);
LADDERFLOW_API const std::vector<PortType>& all_port_types();

// True when a value of type `given` may feed an input declared `expected`
// (a cloud with normals is also a cloud).
LADDERFLOW_API bool port_type_accepts(PortType expected, PortType given);

template <class T>
struct PortTypeOf;
template <> struct PortTypeOf<PointCloud> { static constexpr PortType value = PortType::Cloud; };
template <> struct PortTypeOf<Indices> { static constexpr PortType value = PortType::Indices; };
template <> struct PortTypeOf<Pose> { static constexpr PortType value = PortType::Pose; };
template <> struct PortTypeOf<OrientedBox> { static constexpr PortType value = PortType::Box; };
template <> struct PortTypeOf<KeypointSet> { static constexpr PortType value = PortType::Keypoints; };
template <> struct PortTypeOf<Model> { static constexpr PortType value = PortType::Model; };
template <> struct PortTypeOf<double> { static constexpr PortType value = PortType::Scalar; };
template <> struct PortTypeOf<std::int64_t> { static constexpr PortType value = PortType::Integer; };
template <> struct PortTypeOf<std::string> { static constexpr PortType value = PortType::String; };
template <> struct PortTypeOf<bool> { static constexpr PortType value = PortType::Boolean; };

class LADDERFLOW_API Value {
 public:
  Value() = default;

  // Defined (and explicitly instantiated for each payload type) in the core.
  template <class T>
  static Value of(T payload);

  // A cloud tagged `cloud_normals` even when it has no points (an empty
  // cloud has a normal for each of its points). Throws unless the sizes match.
  static Value cloud_with_normals(PointCloud cloud);

  bool empty() const { return !data_; }
  PortType type() const { return type_; }

  // Number of points for cloud-like values, 0 otherwise (for logs).
  std::size_t point_count() const;

  // The same payload (not merely an equal one).
  bool operator==(const Value& other) const { return type_ == other.type_ && data_ == other.data_; }
  bool operator!=(const Value& other) const { return !(*this == other); }

  template <class T>
  const T& get() const {
    constexpr PortType wanted = PortTypeOf<T>::value;
    if (empty() || !port_type_accepts(wanted, type_)) throw_type_mismatch(wanted);
    return *static_cast<const T*>(data_.get());
  }

 private:
  Value(PortType type, std::shared_ptr<const void> data) : type_(type), data_(std::move(data)) {}
  [[noreturn]] void throw_type_mismatch(PortType wanted) const;

  PortType type_ = PortType::Scalar;
  std::shared_ptr<const void> data_;
};

extern template LADDERFLOW_API Value Value::of<PointCloud>(PointCloud);
extern template LADDERFLOW_API Value Value::of<Indices>(Indices);
extern template LADDERFLOW_API Value Value::of<Pose>(Pose);
extern template LADDERFLOW_API Value Value::of<OrientedBox>(OrientedBox);
extern template LADDERFLOW_API Value Value::of<KeypointSet>(KeypointSet);
extern template LADDERFLOW_API Value Value::of<Model>(Model);
extern template LADDERFLOW_API Value Value::of<double>(double);
extern template LADDERFLOW_API Value Value::of<std::int64_t>(std::int64_t);
extern template LADDERFLOW_API Value Value::of<std::string>(std::string);
extern template LADDERFLOW_API Value Value::of<bool>(bool);

}  // namespace ladderflow
