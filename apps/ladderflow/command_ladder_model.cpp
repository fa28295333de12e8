#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladder_geometry.hpp"
#include "ladderflow/errors.hpp"

namespace ladderflow::cli {

int command_ladder_model(const Args& args) {
  const std::vector<std::string> dims{"inner-width-m", "height-m",    "rail-depth-m",   "rail-width-m",
                                      "rung-pitch-m",  "first-rung-m", "rung-diameter-m"};
  std::set<std::string> options(dims.begin(), dims.end());
  const auto line = parse_command_line(args, options, {"help", "square-rungs"});
  if (line.flag("help") || line.positionals.size() != 1) {
    std::cout << "usage: ladderflow ladder-model OUT.stl|OUT.ply|OUT.obj [--inner-width-m W] [--height-m H]\n"
                 "         [--rail-depth-m D] [--rail-width-m W] [--rung-pitch-m P] [--first-rung-m Z]\n"
                 "         [--rung-diameter-m D] [--square-rungs]\n"
                 "Writes the parametric ladder as a CAD mesh in the model frame (metres).\n";
    return line.flag("help") ? 0 : 2;
  }
  sim::LadderSpec spec;
  double* fields[] = {&spec.inner_width_m, &spec.height_m,      &spec.rail_depth_m,  &spec.rail_width_m,
                      &spec.rung_pitch_m,  &spec.first_rung_m, &spec.rung_diameter_m};
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const std::string text = line.option(dims[i]);
    if (text.empty()) continue;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !(v > 0) || v > 100)
      throw UsageError("--" + dims[i] + " takes a length in metres (0 to 100), not '" + text + "'");
    *fields[i] = v;
  }
  spec.square_rungs = line.flag("square-rungs");
  const std::string& out = line.positionals[0];
  const auto mesh = sim::triangulate(sim::ladder_primitives(spec));
  const std::string ext = out.size() > 4 ? out.substr(out.size() - 4) : "";
  if (ext != ".stl" && ext != ".ply" && ext != ".obj") throw UsageError(out + ": the model is written as .stl, .ply or .obj");
  try {
    if (ext == ".stl") sim::write_binary_stl(out, mesh);
    else if (ext == ".obj") sim::write_obj(out, mesh);
    else sim::write_ascii_ply(out, mesh);
  } catch (const std::runtime_error& e) {
    throw RunError(e.what());
  }
  std::cerr << out << ": " << mesh.triangles.size() << " triangles\n";
  return 0;
}

}  // namespace ladderflow::cli
