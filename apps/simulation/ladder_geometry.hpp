// The parametric ladder: rails and rungs as solid primitives in the model
// frame of ../shared/conventions.md (origin on the floor midway between the
// rail feet, x along the rungs, y out of the climbing face, z up the
// rails). The same primitives are ray cast by the simulator and
// triangulated into the CAD mesh the detector's model is sampled from.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ladderflow::sim {

struct LadderSpec {
  // Defaults: a common fixed steel ladder (EN ISO 14122-4 / OSHA 1910.23
  // proportions): 450 mm clear width, rungs of 25 mm round bar every
  // 300 mm, rails of 50 x 25 mm rectangular tube (50 mm deep, front to
  // back), 3 m tall.
  double inner_width_m = 0.45;
  double height_m = 3.0;
  double rail_depth_m = 0.05;   // along y
  double rail_width_m = 0.025;  // along x
  double rung_pitch_m = 0.30;
  double first_rung_m = 0.30;
  double rung_diameter_m = 0.025;
  bool square_rungs = false;    // a square section of side rung_diameter_m
};

// A solid: a box (half extents) or a cylinder along its local z (radius,
// half length), placed by `pose` (local -> parent). A curved wall is the
// open side of such a cylinder without caps, a surface hit from inside as
// from outside (a tower's or a tank's wall); triangulate() leaves it out,
// as it does the floor plane.
struct Primitive {
  enum class Kind { Box, Cylinder, Plane, CurvedWall } kind = Kind::Box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();  // box
  double radius = 0;                                    // cylinder, curved wall
  double half_length = 0;                               // cylinder, curved wall
};

std::vector<Primitive> ladder_primitives(const LadderSpec& spec);

// Rung centre heights along the rails (model z), bottom to top.
std::vector<double> rung_heights(const LadderSpec& spec);

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
};

Mesh triangulate(const std::vector<Primitive>& primitives, int cylinder_segments = 24);

// Writers for the CAD formats the model reader accepts. All write atomically (temporary file, then rename). Throw on failure.
void write_binary_stl(const std::string& path, const Mesh& mesh);
void write_ascii_ply(const std::string& path, const Mesh& mesh);
void write_obj(const std::string& path, const Mesh& mesh);

}  // namespace ladderflow::sim
