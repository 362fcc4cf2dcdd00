#include "report/design_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "report/html_report.hpp"

namespace glab {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 9;  // mm around each view, for its dimensions

std::string num(double v, int decimals = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// One orthographic view in millimetres: u to the right, v up (SVG's y is -v).
class View {
 public:
  View(std::string title, double u0, double u1, double v0, double v1)
      : title_(std::move(title)), u0_(u0 - kMargin), u1_(u1 + kMargin), v0_(v0 - kMargin), v1_(v1 + kMargin) {}

  void polygon(const std::vector<std::pair<double, double>>& uv, const char* cls) {
    body_ << "<polygon class=\"" << cls << "\" points=\"";
    for (const auto& [u, v] : uv) body_ << num(u, 4) << "," << num(-v, 4) << " ";
    body_ << "\"/>";
  }
  void rect(double u0, double v0, double u1, double v1, const char* cls) {
    polygon({{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}, cls);
  }
  void line(double u0, double v0, double u1, double v1, const char* cls) {
    body_ << "<line class=\"" << cls << "\" x1=\"" << num(u0, 4) << "\" y1=\"" << num(-v0, 4) << "\" x2=\""
          << num(u1, 4) << "\" y2=\"" << num(-v1, 4) << "\"/>";
  }
  void circle(double u, double v, double r, const char* cls) {
    body_ << "<circle class=\"" << cls << "\" cx=\"" << num(u, 4) << "\" cy=\"" << num(-v, 4) << "\" r=\""
          << num(r, 4) << "\"/>";
  }
  void text(double u, double v, const std::string& s, const char* cls = "note") {
    body_ << "<text class=\"" << cls << "\" x=\"" << num(u, 3) << "\" y=\"" << num(-v, 3) << "\">" << html_escape(s)
          << "</text>";
  }
  // A dimension between two points along u (horizontal) or v, drawn at `at` on the other axis.
  void dimension(const std::string& name, bool horizontal, double from, double to, double at) {
    const double value = std::abs(to - from);
    body_ << "<g class=\"dim\" data-name=\"" << name << "\" data-from=\"" << num(from, 6) << "\" data-to=\""
          << num(to, 6) << "\" data-scale=\"1\">";
    if (horizontal) {
      line(from, at, to, at, "dimline");
      for (double u : {from, to}) line(u, at - 1.2, u, at + 1.2, "dimline");
      text((from + to) / 2, at + 1, num(value), "dimtext");
    } else {
      line(at, from, at, to, "dimline");
      for (double v : {from, to}) line(at - 1.2, v, at + 1.2, v, "dimline");
      text(at + 1.5, (from + to) / 2, num(value), "dimtext left");
    }
    body_ << "</g>";
  }
  // Millimetres of paper: 1:1 up to `fit` mm wide, smaller beyond.
  std::string svg(double fit) const {
    const double w = u1_ - u0_, h = v1_ - v0_, scale = std::min(1.0, fit / w);
    std::ostringstream out;
    out << "<figure class=\"view\"><figcaption>" << html_escape(title_) << (scale < 1 ? ", scale " + num(scale, 2) : ", 1:1")
        << "</figcaption><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w * scale) << "mm\" height=\""
        << num(h * scale) << "mm\" viewBox=\"" << num(u0_, 4) << " " << num(-v1_, 4) << " " << num(w, 4) << " "
        << num(h, 4) << "\">" << body_.str() << "</svg></figure>";
    return out.str();
  }

 private:
  std::string title_;
  double u0_, u1_, v0_, v1_;
  std::ostringstream body_;
};

// The finger's outline in its section y = 0 (x along, z through it), in mm: the face with its V below, the back with
// its chamfer above.
std::vector<std::pair<double, double>> side_outline(const FingerDesign& d) {
  std::vector<double> xs = {0, d.length};
  const double x_tcp = d.length - d.tcp_offset;
  if (has_cutout(d) && std::abs(std::cos(d.cut_tilt)) > 1e-9) {
    const double half = cutout_half_width(d) / std::abs(std::cos(d.cut_tilt));
    for (double x : {x_tcp - half, x_tcp, x_tcp + half})
      if (x > 0 && x < d.length) xs.push_back(x);
  }
  std::sort(xs.begin(), xs.end());
  std::vector<std::pair<double, double>> uv;
  for (double x : xs) uv.emplace_back(x * 1e3, finger_face(d, x, 0) * 1e3);
  std::vector<double> top = {d.length};
  const double x_break = chamfer_start(d);
  if (has_chamfer(d) && x_break > 0 && x_break < d.length) top.push_back(x_break);
  top.push_back(0);
  for (double x : top) uv.emplace_back(x * 1e3, finger_back(d, x) * 1e3);
  return uv;
}

struct MountMm {  // the mount in mm: plate across (y, z), holes
  double t = 0, step = 0, cy = 0, cz = 0, fy = 0, fz = 0, sy = 0, sz = 0, r = 0, rc = 0, bore = 0;
  std::vector<std::pair<double, double>> holes;  // (y, z) centres
};

MountMm mount_mm(const FingerDesign& d, const FingerMount& m) {
  MountMm x;
  if (!m.present()) return x;
  const Eigen::Vector2d c = m.centre_for(d) * 1e3;
  x.t = m.thickness * 1e3, x.step = m.step_height * 1e3, x.cy = c.x(), x.cz = c.y();
  x.fy = m.footprint.x() * 1e3, x.fz = m.footprint.y() * 1e3, x.sy = m.step_footprint.x() * 1e3;
  x.sz = m.step_footprint.y() * 1e3, x.r = m.hole_diameter * 5e2, x.rc = m.counterbore_diameter * 5e2;
  x.bore = m.counterbore_depth * 1e3;
  for (const Eigen::Vector2d& h : m.holes) x.holes.emplace_back(c.x() + h.x() * 1e3, c.y() + h.y() * 1e3);
  return x;
}

std::string side_view(const FingerDesign& d, const MountMm& m) {
  const double L = d.length * 1e3, w = d.width * 1e3, x_tcp = L - d.tcp_offset * 1e3;
  const double z0 = m.t > 0 ? std::min(0.0, m.cz - m.fz / 2) : 0, z1 = m.t > 0 ? std::max(w, m.cz + m.fz / 2) : w;
  View v("Side (looking along y; face below, back above; section y = 0)", -m.t - m.step, L + 12, z0 - 6, z1 + 6);
  if (m.t > 0) {
    v.rect(-m.t, m.cz - m.fz / 2, 0, m.cz + m.fz / 2, "part");
    if (m.step > 0) v.rect(-m.t - m.step, m.cz - m.sz / 2, -m.t, m.cz + m.sz / 2, "part");
    for (const auto& [hy, hz] : m.holes) {  // hidden: the hole, then the counterbore
      (void)hy;
      const double bore_at = m.rc > 0 ? -m.bore : 0;
      for (double s : {-1.0, 1.0}) {
        v.line(-m.t - m.step, hz + s * m.r, bore_at, hz + s * m.r, "hidden");
        if (m.rc > 0) v.line(-m.bore, hz + s * m.rc, 0, hz + s * m.rc, "hidden");
      }
    }
    v.dimension("mount_thickness", true, -m.t, 0, z0 - 4);
  }
  v.polygon(side_outline(d), "part");
  v.dimension("length", true, 0, L, z1 + 4);
  v.dimension("tcp_offset", true, x_tcp, L, -4);
  v.dimension("width", false, 0, w, L + 4);
  if (has_chamfer(d)) v.dimension("chamfer", false, finger_back(d, d.length) * 1e3, w, L + 10);
  if (has_cutout(d)) v.dimension("cut_depth", false, 0, d.cut_depth * 1e3, x_tcp);
  v.line(x_tcp, -2, x_tcp, -0.5, "mark");
  v.text(x_tcp, -3, "TCP");
  return v.svg(190);
}

std::string face_view(const FingerDesign& d, const MountMm& m) {
  const double L = d.length * 1e3, h = d.depth * 500;
  const double y0 = m.t > 0 ? std::min(-h, m.cy - m.fy / 2) : -h, y1 = m.t > 0 ? std::max(h, m.cy + m.fy / 2) : h;
  View v("Grasping face (looking along -z)", -m.t - m.step, L + 6, y0, y1);
  if (m.t > 0) v.rect(-m.t, m.cy - m.fy / 2, 0, m.cy + m.fy / 2, "part");
  v.rect(0, -h, L, h, "part");
  if (has_cutout(d)) {
    // The groove's apex and edge lines: (x - x_tcp) cos t + y sin t = s, s = 0 and +-half.
    const double x_tcp = L - d.tcp_offset * 1e3, c = std::cos(d.cut_tilt), s = std::sin(d.cut_tilt);
    const double half = cutout_half_width(d) * 1e3;
    for (double at : {-half, 0.0, half}) {
      if (std::abs(c) > 1e-9) {
        const double xa = x_tcp + (at + h * s) / c, xb = x_tcp + (at - h * s) / c;
        v.line(std::clamp(xa, 0.0, L), -h, std::clamp(xb, 0.0, L), h, at == 0 ? "mark" : "edge");
      } else {
        v.line(0, at / s, L, at / s, at == 0 ? "mark" : "edge");
      }
    }
  }
  v.dimension("depth", false, -h, h, L + 3);
  return v.svg(190);
}

std::string end_view(const FingerDesign& d, const MountMm& m) {
  const double h = d.depth * 500, w = d.width * 1e3;
  const double y0 = m.t > 0 ? std::min(-h, m.cy - m.fy / 2) : -h, y1 = m.t > 0 ? std::max(h, m.cy + m.fy / 2) : h;
  const double z0 = m.t > 0 ? std::min(0.0, m.cz - m.fz / 2) : 0, z1 = m.t > 0 ? std::max(w, m.cz + m.fz / 2) : w;
  View v("Base end (looking along -x, from the tip)", y0 - 4, y1 + 10, z0 - 4, z1 + 2);
  if (m.t > 0) {
    v.rect(m.cy - m.fy / 2, m.cz - m.fz / 2, m.cy + m.fy / 2, m.cz + m.fz / 2, "part");
    for (const auto& [hy, hz] : m.holes) {
      if (m.rc > 0) v.circle(hy, hz, m.rc, "edge");
      v.circle(hy, hz, m.r, "hole");
    }
    v.dimension("plate_y", true, m.cy - m.fy / 2, m.cy + m.fy / 2, z0 - 5);
    v.dimension("plate_z", false, m.cz - m.fz / 2, m.cz + m.fz / 2, y1 + 5);
    if (m.holes.size() >= 2 && std::abs(m.holes[1].first - m.holes[0].first) > 1e-9)
      v.dimension("hole_spacing", true, m.holes[0].first, m.holes[1].first, z1 + 1);
  }
  v.rect(-h, 0, h, w, "part");
  return v.svg(85);
}

std::string parameter_rows(const FingerDesign& d) {
  std::string rows;
  for (const ParameterInfo& p : finger_parameters()) {
    const double v = d.*(p.field);
    const std::string value = p.unit == ParameterUnit::metre    ? num(v * 1e3) + " mm"
                              : p.unit == ParameterUnit::radian ? num(v * 180 / kPi, 1) + "°"
                              : p.unit == ParameterUnit::newton ? num(v, 1) + " N"
                                                                : num(v, 3);
    rows += "<tr><td>" + std::string(p.name) + "</td><td class=\"n\">" + value + "</td><td>" + html_escape(p.meaning) +
            "</td></tr>";
  }
  return rows;
}

std::string mount_line(const MountMm& m) {
  if (m.t <= 0) return "no mount: the finger's base is its own";
  std::string s = "plate " + num(m.fy, 1) + " × " + num(m.fz, 1) + " × " + num(m.t, 1) + " mm";
  if (!m.holes.empty()) s += "; " + std::to_string(m.holes.size()) + " holes ⌀" + num(2 * m.r, 2) + " mm";
  if (m.rc > 0) s += ", counterbored ⌀" + num(2 * m.rc, 2) + " mm, " + num(m.bore, 2) + " mm deep";
  if (m.step > 0) s += "; locating step " + num(m.sy, 1) + " × " + num(m.sz, 1) + " × " + num(m.step, 1) + " mm";
  return s;
}

}  // namespace

std::string design_sheet_html(const DesignSheet& s) {
  const FingerDesign& d = s.design;
  const MountMm m = mount_mm(d, s.mount);
  const Feasibility& f = s.feasibility;
  std::ostringstream out;
  out << "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Design sheet: " << html_escape(d.name)
      << "</title><style>"
      << "@page{size:A4;margin:10mm}body{font:9pt sans-serif;margin:0;color:#111}h1{font-size:13pt;margin:0 0 2mm}"
      << "figure{margin:0 0 2mm}figcaption{font-size:8pt;color:#444}.row{display:flex;gap:5mm;align-items:flex-start}"
      << "table{border-collapse:collapse;font-size:8pt}td{padding:0.4mm 1.5mm;border-bottom:0.2mm solid #ddd}"
      << "td.n{text-align:right;white-space:nowrap}.part{fill:#e8edf3;stroke:#123;stroke-width:0.3}"
      << ".hole{fill:#fff;stroke:#123;stroke-width:0.3}.edge{fill:none;stroke:#123;stroke-width:0.2}"
      << ".hidden{stroke:#567;stroke-width:0.2;stroke-dasharray:1 0.6}.mark{stroke:#b00;stroke-width:0.25}"
      << ".dimline{stroke:#06c;stroke-width:0.18}.dimtext{font-size:2.6px;fill:#06c;text-anchor:middle}"
      << ".left{text-anchor:start}.note{font-size:2.4px;fill:#b00;text-anchor:middle}.small{font-size:7.5pt;color:#444}"
      << "</style></head><body>";
  out << "<h1>Design sheet: finger “" << html_escape(d.name) << "”</h1>";
  out << "<p class=\"small\">Dimensions in millimetres, finger frame F: x from the base (where it meets the mount) to "
         "the tip, y across the grasping face, z from the face into the finger. Print at 100 % for 1:1.</p>";
  out << side_view(d, m) << face_view(d, m);
  out << "<div class=\"row\">" << end_view(d, m) << "<div><table>" << parameter_rows(d) << "</table></div></div>";
  out << "<table>"
      << "<tr><td>mount</td><td>" << html_escape(mount_line(m)) << "</td></tr>"
      << "<tr><td>volume</td><td>" << num(f.volume * 1e6, 3) << " cm³ a finger, mount included; V = " << num(f.V, 4)
      << " (limit " << num(s.limits.max_volume * 1e6, 1) << " cm³)</td></tr>"
      << "<tr><td>mass</td><td>" << num(f.volume * s.density * 1e3, 1) << " g a finger in " << html_escape(s.material)
      << " (" << num(s.density, 0) << " kg/m³)</td></tr>"
      << "<tr><td>peak stress</td><td>" << num(f.max_stress * 1e-6, 2) << " MPa at " << num(f.x_at_max * 1e3, 1)
      << " mm from the base, under the closing force " << num(d.force, 1) << " N at the tip; ζ = " << num(f.zeta, 4)
      << " (limit " << num(s.limits.stress_limit * 1e-6, 1) << " MPa)</td></tr>"
      << "<tr><td>made by</td><td>" << html_escape(s.made_by) << "</td></tr></table>";
  if (s.results.empty())
    out << "<p class=\"small\">Indices: not simulated here; <code>gripperlab evaluate</code> or an experiment's report "
           "gives S, R, C, W, A and Q with their intervals.</p>";
  else
    out << s.results;
  out << "</body></html>\n";
  return out.str();
}

}  // namespace glab
