// ladderflow render: top, side and front views of a scan, coloured by
// height, with the estimated ladder (from a result file) and the true one
// (from a truth file) drawn over it. Headless, through cairo.
#include <cairo.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladder_geometry.hpp"
#include "ladderflow/errors.hpp"
#include "ladderflow/single_node.hpp"
#include "result_json.hpp"

namespace ladderflow::cli {

namespace {

struct View {
  const char* title;
  int h_axis, v_axis;  // sensor axes shown horizontally and vertically
  double h_sign;       // -1 puts +y (left) on the left
  int depth_axis;      // drawn far to near along this axis...
  double depth_sign;   // ...which points this way toward the viewer
};

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError(path + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw UsageError(path + ": not valid JSON: " + e.what());
  }
}

sim::LadderSpec spec_from_json(const nlohmann::json& m) {
  sim::LadderSpec s;
  s.inner_width_m = m.value("inner_width_m", s.inner_width_m);
  s.height_m = m.value("height_m", s.height_m);
  s.rail_depth_m = m.value("rail_depth_m", s.rail_depth_m);
  s.rail_width_m = m.value("rail_width_m", s.rail_width_m);
  s.rung_pitch_m = m.value("rung_pitch_m", s.rung_pitch_m);
  s.first_rung_m = m.value("first_rung_m", s.first_rung_m);
  s.rung_diameter_m = m.value("rung_diameter_m", s.rung_diameter_m);
  s.square_rungs = m.value("square_rungs", false);
  return s;
}

struct Overlay {
  Eigen::Matrix4d pose;
  sim::Mesh mesh;
  double r, g, b;
};

void colour_for_height(double t, double& r, double& g, double& b) {
  t = std::clamp(t, 0.0, 1.0);  // blue (low) -> green -> yellow -> red (high)
  r = std::clamp(2.0 * t - 0.5, 0.0, 1.0);
  g = t < 0.5 ? 2.0 * t : 2.0 - 2.0 * t + 0.3;
  b = std::clamp(1.0 - 2.5 * t, 0.0, 1.0);
  g = std::clamp(g, 0.0, 1.0);
}

}  // namespace

int command_render(const Args& args) {
  const auto line = parse_command_line(args, {"result", "truth", "out", "plugin-path", "size"}, {"help"});
  if (line.flag("help") || line.positionals.size() != 1 || line.option("out").empty()) {
    std::cout << "usage: ladderflow render CLOUD.pcd --out FILE.png [--result RESULT.json] [--truth TRUTH.json] [--size PX]\n"
                 "Draws top, side and front views of the scan, coloured by height; the estimated\n"
                 "ladder (result) in magenta, the true one (truth) in white.\n";
    return line.flag("help") ? 0 : 2;
  }
  const int size = line.integer_option("size", 600, 100, 4000);
  PluginRegistry registry(PluginRegistry::default_search_dirs(line.all("plugin-path")));
  Params read;
  read.set("path", line.positionals[0]);
  std::map<std::string, Value> outputs;
  try {
    outputs = run_single_node(registry, "io.read_cloud", read);
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    throw RunError(e.what());
  }
  const auto& cloud = outputs.at("out").get<PointCloud>();
  if (cloud.size() == 0) throw RunError(line.positionals[0] + ": the cloud is empty");

  sim::LadderSpec spec;
  std::vector<Overlay> overlays;
  if (!line.option("truth").empty()) {
    const auto truth = read_json(line.option("truth"));
    for (const auto& ladder : truth.at("ladders")) {
      spec = spec_from_json(ladder.at("model"));
      overlays.push_back({matrix_from_json(ladder.at("T_sensor_model")), sim::triangulate(sim::ladder_primitives(spec), 8), 1, 1, 1});
    }
  }
  if (!line.option("result").empty()) {
    const auto result = read_json(line.option("result"));
    if (result.contains("T_sensor_model") && !result["T_sensor_model"].is_null())
      overlays.push_back({matrix_from_json(result["T_sensor_model"]), sim::triangulate(sim::ladder_primitives(spec), 8),
                          1, 0.1, 0.9});
  }

  // Extent: the 1st to 99th percentile of each axis, so stray far points
  // do not shrink the picture.
  Eigen::Vector3d lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float> v;
    v.reserve(cloud.size());
    for (const auto& p : cloud.points) v.push_back(p[axis]);
    std::sort(v.begin(), v.end());
    lo[axis] = v[v.size() / 100];
    hi[axis] = v[v.size() - 1 - v.size() / 100];
  }
  const View views[3] = {{"top (x forward, up the page)", 1, 0, -1, 2, 1},
                         {"side (x to the right, z up)", 0, 2, 1, 1, -1},
                         {"front (as the sensor sees it)", 1, 2, -1, 0, -1}};
  const int margin = 24;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 3 * size, size + margin);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 0.08, 0.08, 0.1);
  cairo_paint(cr);
  for (int v = 0; v < 3; ++v) {
    const View& view = views[v];
    const double span = std::max(hi[view.h_axis] - lo[view.h_axis], hi[view.v_axis] - lo[view.v_axis]) * 1.05 + 1e-6;
    const double ch = 0.5 * (lo[view.h_axis] + hi[view.h_axis]), cv = 0.5 * (lo[view.v_axis] + hi[view.v_axis]);
    const double scale = size / span;
    auto to_px = [&](const Eigen::Vector3d& p, double& px, double& py) {
      px = v * size + 0.5 * size + view.h_sign * (p[view.h_axis] - ch) * scale;
      py = margin + 0.5 * size - (p[view.v_axis] - cv) * scale;
    };
    cairo_save(cr);
    cairo_rectangle(cr, v * size, margin, size, size);
    cairo_clip(cr);
    std::vector<std::size_t> order(cloud.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return view.depth_sign * cloud.points[a][view.depth_axis] < view.depth_sign * cloud.points[b][view.depth_axis];
    });
    for (std::size_t i : order) {
      const auto& p = cloud.points[i];
      double px, py, r, g, b;
      to_px(p.cast<double>(), px, py);
      colour_for_height((p.z() - lo.z()) / std::max(1e-6, hi.z() - lo.z()), r, g, b);
      cairo_set_source_rgb(cr, r, g, b);
      cairo_rectangle(cr, px, py, 1.2, 1.2);
      cairo_fill(cr);
    }
    cairo_set_line_width(cr, 1.0);
    for (const auto& overlay : overlays) {
      cairo_set_source_rgba(cr, overlay.r, overlay.g, overlay.b, 0.8);
      for (const auto& t : overlay.mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector4d a(overlay.mesh.vertices[t[k]].x(), overlay.mesh.vertices[t[k]].y(), overlay.mesh.vertices[t[k]].z(), 1);
          const Eigen::Vector4d b(overlay.mesh.vertices[t[(k + 1) % 3]].x(), overlay.mesh.vertices[t[(k + 1) % 3]].y(),
                                  overlay.mesh.vertices[t[(k + 1) % 3]].z(), 1);
          double ax, ay, bx, by;
          to_px((overlay.pose * a).head<3>(), ax, ay);
          to_px((overlay.pose * b).head<3>(), bx, by);
          cairo_move_to(cr, ax, ay);
          cairo_line_to(cr, bx, by);
        }
      }
      cairo_stroke(cr);
    }
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 14);
    cairo_move_to(cr, v * size + 8, 17);
    cairo_show_text(cr, view.title);
  }
  cairo_destroy(cr);
  const std::string out = line.option("out");
  const std::string temporary = out + ".tmp.png";
  const auto status = cairo_surface_write_to_png(surface, temporary.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || std::rename(temporary.c_str(), out.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw RunError(out + ": cannot write the picture");
  }
  std::cerr << out << ": " << cloud.size() << " points drawn\n";
  return 0;
}

}  // namespace ladderflow::cli
