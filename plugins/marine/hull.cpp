// Hull meshes (box, cylinder, STL/OBJ through Assimp) and the clipped wetted-surface integrals
// (equations in hull.hpp).
#include "hull.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace scn::plugins::marine {
namespace {

// Merges vertices with bitwise equal coordinates and drops degenerate triangles.
void weld(Hull& h) {
  std::map<std::tuple<double, double, double>, int> index;
  std::vector<Vec3> vertices;
  std::vector<int> remap(h.vertices.size());
  for (std::size_t i = 0; i < h.vertices.size(); ++i) {
    const Vec3& v = h.vertices[i];
    const auto [it, fresh] = index.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(vertices.size()));
    if (fresh) vertices.push_back(v);
    remap[i] = it->second;
  }
  std::vector<std::array<int, 3>> tris;
  for (const auto& t : h.triangles) {
    const std::array<int, 3> u{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) tris.push_back(u);
  }
  h.vertices = std::move(vertices);
  h.triangles = std::move(tris);
}

std::vector<double> divide(double lo, double hi, double panel) {
  const int n = panel > 0 ? std::max(1, static_cast<int>(std::ceil((hi - lo) / panel - 1e-9))) : 1;
  std::vector<double> c(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) c[static_cast<std::size_t>(i)] = i == n ? hi : lo + (hi - lo) * i / n;
  return c;
}

// A grid of quads on the plane coordinate[w] = value, spanned by axes u and v (u × v outward).
void grid(Hull& h, int u, int v, int w, double value, const std::vector<double>& us, const std::vector<double>& vs) {
  const int base = static_cast<int>(h.vertices.size());
  const int nu = static_cast<int>(us.size()), nv = static_cast<int>(vs.size());
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      Vec3 p;
      p[u] = us[static_cast<std::size_t>(i)];
      p[v] = vs[static_cast<std::size_t>(j)];
      p[w] = value;
      h.vertices.push_back(p);
    }
  auto at = [&](int i, int j) { return base + j * nu + i; };
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) {
      h.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      h.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

// ∫ f g dA / A over a triangle for linear f, g given at its corners.
inline double pair(const double* f, const double* g) {
  return (f[0] * g[0] + f[1] * g[1] + f[2] * g[2] + (f[0] + f[1] + f[2]) * (g[0] + g[1] + g[2])) / 12.0;
}

struct Corner {
  Vec3 r;      // relative to O
  double h;    // z − η (≤ 0 wet)
  double e;    // η − O_z
};

void add_triangle(const Corner& a, const Corner& b, const Corner& c, double rho_g, Wetted& w, Vec3& first) {
  const Vec3 nA = 0.5 * (b.r - a.r).cross(c.r - a.r);  // outward normal times area
  const double h[3] = {a.h, b.h, c.h};
  const double x[3] = {a.r.x(), b.r.x(), c.r.x()}, y[3] = {a.r.y(), b.r.y(), c.r.y()}, z[3] = {a.r.z(), b.r.z(), c.r.z()};
  const double zm[3] = {0.5 * (a.r.z() + a.e), 0.5 * (b.r.z() + b.e), 0.5 * (c.r.z() + c.e)};
  const double one[3] = {1, 1, 1};
  const double hm = pair(h, one);
  w.volume += hm * nA.z();
  first += Vec3(pair(x, h), pair(y, h), pair(h, zm)) * nA.z();
  w.force += rho_g * hm * nA;
  w.moment += rho_g * Vec3(pair(x, h), pair(y, h), pair(z, h)).cross(nA);
  w.area -= nA.z();
  w.sx -= pair(x, one) * nA.z();
  w.sy -= pair(y, one) * nA.z();
  w.sxx -= pair(x, x) * nA.z();
  w.syy -= pair(y, y) * nA.z();
  w.sxy -= pair(x, y) * nA.z();
}

}  // namespace

double Hull::volume() const {
  double v = 0;
  for (const auto& t : triangles) v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]])) / 6.0;
  return v;
}

double Hull::keel() const {
  double z = std::numeric_limits<double>::infinity();
  for (const Vec3& v : vertices) z = std::min(z, v.z());
  return z;
}

Hull box_hull(const Vec3& size, const Vec3& centre, double panel) {
  const Vec3 a = 0.5 * size;
  const auto xs = divide(-a.x(), a.x(), panel), ys = divide(-a.y(), a.y(), panel), zs = divide(-a.z(), a.z(), panel);
  Hull h;
  grid(h, 0, 1, 2, a.z(), xs, ys);   // deck, +z
  grid(h, 1, 0, 2, -a.z(), ys, xs);  // bottom, −z
  grid(h, 1, 2, 0, a.x(), ys, zs);   // +x
  grid(h, 2, 1, 0, -a.x(), zs, ys);  // −x
  grid(h, 2, 0, 1, a.y(), zs, xs);   // +y
  grid(h, 0, 2, 1, -a.y(), xs, zs);  // −y
  weld(h);
  for (Vec3& v : h.vertices) v += centre;
  return h;
}

Hull cylinder_hull(double radius, double length, const Vec3& centre, int segments, double panel) {
  const int n = std::max(3, segments);
  const double step = 2.0 * std::numbers::pi / n;
  const double r = radius * std::sqrt(step / std::sin(step));  // polygon area = π radius²
  const auto zs = divide(-0.5 * length, 0.5 * length, panel);
  const int nz = static_cast<int>(zs.size());
  Hull h;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < n; ++i)
      h.vertices.emplace_back(r * std::cos(i * step), r * std::sin(i * step), zs[static_cast<std::size_t>(k)]);
  auto at = [&](int i, int k) { return k * n + (i % n); };
  for (int k = 0; k + 1 < nz; ++k)
    for (int i = 0; i < n; ++i) {
      h.triangles.push_back({at(i, k), at(i + 1, k), at(i + 1, k + 1)});
      h.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i, k + 1)});
    }
  const int bottom = static_cast<int>(h.vertices.size());
  h.vertices.emplace_back(0, 0, zs.front());
  h.vertices.emplace_back(0, 0, zs.back());
  for (int i = 0; i < n; ++i) {
    h.triangles.push_back({bottom, at(i + 1, 0), at(i, 0)});
    h.triangles.push_back({bottom + 1, at(i, nz - 1), at(i + 1, nz - 1)});
  }
  for (Vec3& v : h.vertices) v += centre;
  return h;
}

void check_closed(Hull& hull, const std::string& who) {
  if (hull.triangles.size() < 4) throw std::runtime_error(who + ": the hull has fewer than 4 triangles");
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : hull.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (count != 1 || back == edges.end() || back->second != 1) {
      const Vec3& a = hull.vertices[e.first];
      const Vec3& b = hull.vertices[e.second];
      throw std::runtime_error(who + ": the hull is not a closed, consistently oriented surface (edge (" +
                               std::to_string(a.x()) + ", " + std::to_string(a.y()) + ", " + std::to_string(a.z()) +
                               ") – (" + std::to_string(b.x()) + ", " + std::to_string(b.y()) + ", " +
                               std::to_string(b.z()) + ") is used by " +
                               std::to_string(count + (back == edges.end() ? 0 : back->second)) +
                               " triangles, a closed hull uses each edge twice)");
    }
  }
  if (hull.volume() < 0)
    for (auto& t : hull.triangles) std::swap(t[1], t[2]);
}

Hull read_hull(const std::string& path, double scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error("cannot read the hull mesh '" + path + "': " + importer.GetErrorString());
  Hull h;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(h.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      h.vertices.emplace_back(scale * v.x, scale * v.y, scale * v.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      h.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                             base + static_cast<int>(face.mIndices[2])});
    }
  }
  weld(h);
  check_closed(h, "hull mesh '" + path + "'");
  return h;
}

void place(const Hull& hull, const Mat3& R, const Vec3& p, std::vector<Vec3>& world) {
  world.resize(hull.vertices.size());
  for (std::size_t i = 0; i < hull.vertices.size(); ++i) world[i] = R * hull.vertices[i] + p;
}

Wetted integrate(const Hull& hull, const std::vector<Vec3>& world, const std::vector<double>& eta, double rho_g,
                 const Vec3& O) {
  Wetted w;
  Vec3 first = Vec3::Zero();
  for (const auto& t : hull.triangles) {
    Corner c[3];
    int wet = 0;
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::size_t>(t[k]);
      c[k] = {world[i] - O, world[i].z() - eta[i], eta[i] - O.z()};
      wet += c[k].h <= 0.0;
    }
    if (wet == 0) continue;
    if (wet == 3) {
      add_triangle(c[0], c[1], c[2], rho_g, w, first);
      continue;
    }
    // Sutherland–Hodgman against h ≤ 0: the wetted polygon (3 or 4 corners) in the same order.
    Corner poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Corner& a = c[k];
      const Corner& b = c[(k + 1) % 3];
      if (a.h <= 0.0) poly[n++] = a;
      if ((a.h <= 0.0) != (b.h <= 0.0)) {
        const double s = a.h / (a.h - b.h);
        poly[n++] = {a.r + s * (b.r - a.r), 0.0, a.e + s * (b.e - a.e)};
      }
    }
    for (int k = 1; k + 1 < n; ++k) add_triangle(poly[0], poly[k], poly[k + 1], rho_g, w, first);
  }
  w.centre = w.volume > 0 ? Vec3(O + first / w.volume) : O;
  return w;
}

}  // namespace scn::plugins::marine
