// VTK XML PolyData series (.vtp per frame, .pvd index) of the bodies and wires, written
// directly: the format is small and documented (VTK File Formats, "XML File Formats"),
// and Debian's libvtk9-dev would bring ~190 packages for it.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scn/report/report.hpp"

namespace scn::report {

namespace fs = std::filesystem;

namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>;

// R = Rz(yaw)·Ry(pitch)·Rx(roll), the convention of the time series' roll, pitch, yaw.
M3 rotation(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  return {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
           {-sp, cp * sr, cp * cr}}};
}

struct Pose {
  V3 p{0, 0, 0};
  M3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  [[nodiscard]] V3 apply(const V3& x) const {
    V3 y{};
    for (int i = 0; i < 3; ++i) y[i] = p[i] + R[i][0] * x[0] + R[i][1] * x[1] + R[i][2] * x[2];
    return y;
  }
};

V3 vec(const Json& j) {
  V3 v{0, 0, 0};
  if (j.is_array() && j.size() == 3) {
    for (int i = 0; i < 3; ++i) v[i] = j[i].get<double>();
  }
  return v;
}

// A shape as triangles in body axes: box, cylinder (axis z) or sphere, centred at `c`.
struct Mesh {
  std::vector<V3> points;
  std::vector<std::array<int, 3>> triangles;
};

Mesh shape_mesh(const std::string& kind, const V3& size, const V3& c) {
  Mesh m;
  auto add = [&m, &c](double x, double y, double z) {
    m.points.push_back({c[0] + x, c[1] + y, c[2] + z});
    return static_cast<int>(m.points.size() - 1);
  };
  if (kind == "box") {
    const double a = size[0] / 2, b = size[1] / 2, h = size[2] / 2;
    for (int i = 0; i < 8; ++i) add(i & 1 ? a : -a, i & 2 ? b : -b, i & 4 ? h : -h);
    const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : f) {
      m.triangles.push_back({q[0], q[1], q[2]});
      m.triangles.push_back({q[0], q[2], q[3]});
    }
  } else if (kind == "cylinder") {
    const int n = 24;
    const double r = size[0], h = size[2] / 2;
    const int top = add(0, 0, h), bottom = add(0, 0, -h);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      add(r * std::cos(a), r * std::sin(a), h);
      add(r * std::cos(a), r * std::sin(a), -h);
    }
    for (int i = 0; i < n; ++i) {
      const int t0 = 2 + 2 * i, b0 = t0 + 1, t1 = 2 + 2 * ((i + 1) % n), b1 = t1 + 1;
      m.triangles.push_back({top, t0, t1});
      m.triangles.push_back({bottom, b1, b0});
      m.triangles.push_back({t0, b0, b1});
      m.triangles.push_back({t0, b1, t1});
    }
  } else if (kind == "sphere") {
    const int nu = 24, nv = 12;
    const double r = size[0];
    for (int j = 0; j <= nv; ++j) {
      const double v = M_PI * j / nv;
      for (int i = 0; i < nu; ++i) {
        const double u = 2 * M_PI * i / nu;
        add(r * std::sin(v) * std::cos(u), r * std::sin(v) * std::sin(u), r * std::cos(v));
      }
    }
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const int a = j * nu + i, b = j * nu + (i + 1) % nu, c2 = a + nu, d = b + nu;
        if (j > 0) m.triangles.push_back({a, b, d});
        if (j + 1 < nv) m.triangles.push_back({a, d, c2});
      }
    }
  }
  return m;
}

void write_array(std::ostream& os, const char* type, const char* name, int comps, const std::vector<double>& v) {
  os << "<DataArray type=\"" << type << "\"";
  if (name) os << " Name=\"" << name << "\"";
  if (comps > 1) os << " NumberOfComponents=\"" << comps << "\"";
  os << " format=\"ascii\">\n";
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", v[i]);
    os << buf << ((i + 1) % 12 == 0 ? "\n" : " ");
  }
  os << "\n</DataArray>\n";
}

}  // namespace

VtkSummary write_vtk(const Results& r, const std::string& out_dir, std::size_t max_frames) {
  const TimeSeries& ts = r.series;
  fs::create_directories(out_dir);
  if (!fs::is_directory(out_dir)) throw ReportError(out_dir + ": cannot create the folder");

  // Bodies: shape and how to pose it (fixed pose, or the six pose columns).
  struct BodyDraw {
    std::string name;
    Mesh mesh;
    bool fixed = false;
    Pose pose;                        // fixed bodies
    std::array<int, 6> cols{-1, -1, -1, -1, -1, -1};
  };
  std::vector<BodyDraw> bodies;
  std::map<std::string, std::size_t> body_index;
  auto pose_cols = [&ts](const std::string& b) {
    std::array<int, 6> c{};
    const char* s[] = {".x", ".y", ".z", ".roll", ".pitch", ".yaw"};
    for (int i = 0; i < 6; ++i) c[static_cast<std::size_t>(i)] = ts.find(b + s[i]);
    return c;
  };
  if (r.model.is_object()) {
    for (const Json& b : r.model.value("bodies", Json::array())) {
      BodyDraw d;
      d.name = b.value("name", "");
      const Json shape = b.value("shape", Json::object());
      d.mesh = shape_mesh(shape.value("kind", "none"), vec(shape.value("size", Json())), vec(b.value("center", Json())));
      d.fixed = b.value("fixed", false);
      if (b.contains("pose")) {
        const V3 rpy = vec(b["pose"].value("rpy", Json()));
        d.pose = Pose{vec(b["pose"].value("position", Json())), rotation(rpy[0], rpy[1], rpy[2])};
      }
      d.cols = pose_cols(d.name);
      body_index[d.name] = bodies.size();
      bodies.push_back(std::move(d));
    }
  } else {
    for (const Column& c : ts.columns) {
      if (c.name.size() > 4 && c.name.compare(c.name.size() - 4, 4, ".yaw") == 0) {
        BodyDraw d;
        d.name = c.name.substr(0, c.name.size() - 4);
        d.cols = pose_cols(d.name);
        body_index[d.name] = bodies.size();
        bodies.push_back(std::move(d));
      }
    }
  }
  auto pose_at = [&](const BodyDraw& b, std::size_t i) {
    if (b.fixed || b.cols[0] < 0) return b.pose;
    std::array<double, 6> q{};
    for (std::size_t k = 0; k < 6; ++k) q[k] = b.cols[k] < 0 ? 0.0 : ts.values[static_cast<std::size_t>(b.cols[k])][i];
    return Pose{{q[0], q[1], q[2]}, rotation(q[3], q[4], q[5])};
  };

  struct WireDraw {
    std::string name, body_a, body_b;
    V3 pa{}, pb{};
    int tension = -1, slack = -1;
  };
  std::vector<WireDraw> wires;
  if (r.model.is_object()) {
    for (const Json& w : r.model.value("wires", Json::array())) {
      WireDraw d;
      d.name = w.value("name", "");
      d.body_a = w["a"].value("body", "");
      d.body_b = w["b"].value("body", "");
      d.pa = vec(w["a"].value("position", Json()));
      d.pb = vec(w["b"].value("position", Json()));
      d.tension = ts.find(d.name + ".tension");
      d.slack = ts.find(d.name + ".slack");
      wires.push_back(std::move(d));
    }
  }
  auto world_point = [&](const std::string& body, const V3& p, std::size_t i) {
    const auto it = body_index.find(body);
    return it == body_index.end() ? p : pose_at(bodies[it->second], i).apply(p);
  };

  const std::vector<std::size_t> frames = uniform_indices(ts.rows(), max_frames);
  std::ostringstream pvd;
  pvd.precision(10);
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  char name[64];
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::size_t i = frames[f];
    const double t = ts.values[0][i];
    // Bodies: triangles of every shape; a body without a shape is one vertex at its origin.
    std::vector<double> pts, conn_v, off_v, conn_p, off_p, id_v, id_p;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Pose P = pose_at(bodies[b], i);
      const std::size_t base = pts.size() / 3;
      if (bodies[b].mesh.triangles.empty()) {
        for (double x : P.p) pts.push_back(x);
        conn_v.push_back(static_cast<double>(base));
        off_v.push_back(static_cast<double>(conn_v.size()));
        id_v.push_back(static_cast<double>(b));
        continue;
      }
      for (const V3& x : bodies[b].mesh.points) {
        for (double y : P.apply(x)) pts.push_back(y);
      }
      for (const auto& tri : bodies[b].mesh.triangles) {
        for (int k : tri) conn_p.push_back(static_cast<double>(base + static_cast<std::size_t>(k)));
        off_p.push_back(static_cast<double>(conn_p.size()));
        id_p.push_back(static_cast<double>(b));
      }
    }
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n"
       << "<Piece NumberOfPoints=\"" << pts.size() / 3 << "\" NumberOfVerts=\"" << off_v.size()
       << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << off_p.size() << "\">\n<Points>\n";
    write_array(os, "Float64", "Points", 3, pts);
    os << "</Points>\n<Verts>\n";
    write_array(os, "Int64", "connectivity", 1, conn_v);
    write_array(os, "Int64", "offsets", 1, off_v);
    os << "</Verts>\n<Polys>\n";
    write_array(os, "Int64", "connectivity", 1, conn_p);
    write_array(os, "Int64", "offsets", 1, off_p);
    os << "</Polys>\n<CellData Scalars=\"body\">\n";
    std::vector<double> ids = id_v;
    ids.insert(ids.end(), id_p.begin(), id_p.end());
    write_array(os, "Int32", "body", 1, ids);
    os << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    std::snprintf(name, sizeof name, "bodies_%05zu.vtp", f);
    std::ofstream(fs::path(out_dir) / name) << os.str();
    pvd << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";

    // Wires: one line each, tension and slack as cell data.
    std::vector<double> wp, wc, wo, tension, slack;
    for (const WireDraw& w : wires) {
      for (double x : world_point(w.body_a, w.pa, i)) wp.push_back(x);
      for (double x : world_point(w.body_b, w.pb, i)) wp.push_back(x);
      wc.push_back(static_cast<double>(wp.size() / 3 - 2));
      wc.push_back(static_cast<double>(wp.size() / 3 - 1));
      wo.push_back(static_cast<double>(wc.size()));
      tension.push_back(w.tension < 0 ? 0.0 : ts.values[static_cast<std::size_t>(w.tension)][i]);
      slack.push_back(w.slack < 0 ? 0.0 : ts.values[static_cast<std::size_t>(w.slack)][i]);
    }
    std::ostringstream ow;
    ow << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n"
       << "<Piece NumberOfPoints=\"" << wp.size() / 3 << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << wo.size()
       << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n";
    write_array(ow, "Float64", "Points", 3, wp);
    ow << "</Points>\n<Lines>\n";
    write_array(ow, "Int64", "connectivity", 1, wc);
    write_array(ow, "Int64", "offsets", 1, wo);
    ow << "</Lines>\n<CellData Scalars=\"tension\">\n";
    write_array(ow, "Float64", "tension", 1, tension);
    write_array(ow, "Int32", "slack", 1, slack);
    ow << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    std::snprintf(name, sizeof name, "wires_%05zu.vtp", f);
    std::ofstream(fs::path(out_dir) / name) << ow.str();
    pvd << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"1\" file=\"" << name << "\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  const fs::path index = fs::path(out_dir) / "scene.pvd";
  std::ofstream(index) << pvd.str();
  if (!fs::exists(index)) throw ReportError(index.string() + ": cannot write");
  return VtkSummary{frames.size(), index.string()};
}

}  // namespace scn::report
