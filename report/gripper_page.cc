#include "report/gripper_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "gripper/gripper_drawing.h"
#include "io/html.h"
#include "report/assets.h"

namespace grasp::report {
namespace {

/// Triangles per mesh at most, as on the object pages.
constexpr int kMaxDrawnTriangles = 3000;

Json Rounded(double value) {
  if (!std::isfinite(value)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof(text), "%.7g", value);
  return std::strtod(text, nullptr);
}

/// JSON text safe inside a <script> element.
std::string ScriptJson(const Json& data) {
  std::string out;
  for (char c : data.dump(-1, ' ', false, Json::error_handler_t::replace)) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

Json GripperPageData(const gripper::Gripper& gripper, const gripper::Configuration& configuration,
                     const std::string& configuration_text, const std::string& notes) {
  const gripper::GripperModel model = gripper::BuildGripperModel(gripper);
  gripper::GripperDrawer drawer(model);
  std::map<const geometry::TriangleMesh*, int> index;
  Json meshes = Json::array(), parts = Json::array();
  Eigen::AlignedBox3d box;
  for (const gripper::DrawnPart& part : drawer.Draw(configuration)) {
    if (!part.mesh || part.mesh->num_triangles() == 0) continue;
    const auto [it, added] = index.emplace(part.mesh.get(), static_cast<int>(meshes.size()));
    if (added) {
      const auto drawn = gripper::SimplifyForDrawing(part.mesh, kMaxDrawnTriangles);
      Json m, vertices = Json::array(), triangles = Json::array();
      for (int v = 0; v < drawn->num_vertices(); ++v) {
        for (int k = 0; k < 3; ++k) vertices.push_back(Rounded(drawn->vertices(v, k)));
      }
      for (int f = 0; f < drawn->num_triangles(); ++f) {
        for (int k = 0; k < 3; ++k) triangles.push_back(drawn->triangles(f, k));
      }
      m["vertices"] = vertices;
      m["triangles"] = triangles;
      meshes.push_back(m);
    }
    Json entry = Json::array({it->second, part.contact ? 1 : 0});
    const Eigen::Matrix4d X = part.X_GP.matrix();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) entry.push_back(Rounded(X(i, j)));
    }
    parts.push_back(entry);
    for (int v = 0; v < part.mesh->num_vertices(); ++v) {
      box.extend(part.X_GP * Eigen::Vector3d(part.mesh->vertices.row(v).transpose()));
    }
  }
  Json data;
  data["name"] = gripper.name();
  data["kind"] = gripper::ToString(gripper.kind);
  data["configuration"] = configuration_text;
  data["notes"] = notes;
  data["meshes"] = meshes;
  data["parts"] = parts;
  const Eigen::Vector3d centre =
      box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(box.center());
  data["centre"] = Json::array({Rounded(centre.x()), Rounded(centre.y()), Rounded(centre.z())});
  data["extent"] = box.isEmpty() ? Json(0.1) : Rounded(0.5 * box.sizes().norm());
  return data;
}

std::string GripperPageHtml(const Json& data) {
  const std::string title = "grasp gripper: " + data.value("name", std::string("gripper"));
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += "<title>" + io::HtmlEscape(title) + "</title>\n";
  html += "<style>\n\n" + std::string(assets::kReportCss) + "</style>\n</head>\n";
  html += "<body>\n\n" + std::string(assets::kGripperPageBody);
  html +=
      "<script type=\"application/json\" id=\"gripper-data\">" + ScriptJson(data) + "</script>\n";
  html += assets::Scene3dScripts();
  html +=
      "<script>\n\n" + std::string(assets::kGripperPageScript) + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace grasp::report
