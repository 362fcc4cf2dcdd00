#include "geometry/mesh_repair.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <set>
#include <sstream>
#include <unordered_map>

#include "geometry/detail/polygon.hpp"
#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/ray_caster.hpp"

namespace glab {
namespace {

using Face = std::array<int, 3>;

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << metres * 1e3 << " mm";
  return s.str();
}

// Step 1: merge vertices within `tol` (grid hashing with the 27 neighbouring cells), then drop unused ones.
std::size_t weld_vertices(TriangleMesh& mesh, double tol) {
  if (mesh.vertices.empty() || tol <= 0) return 0;
  struct CellHash {
    std::size_t operator()(const std::array<long long, 3>& c) const {
      return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const std::array<long long, 3> cell = {static_cast<long long>(std::floor(p.x() / tol)),
                                           static_cast<long long>(std::floor(p.y() / tol)),
                                           static_cast<long long>(std::floor(p.z() / tol))};
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == grid.end()) continue;
          for (int k : it->second)
            if ((kept[k] - p).norm() <= tol) {
              found = k;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(kept.size());
      kept.push_back(p);
      grid[cell].push_back(found);
    }
    remap[i] = found;
  }
  for (auto& f : mesh.faces)
    for (int& v : f) v = remap[v];
  const std::size_t merged = mesh.vertices.size() - kept.size();
  mesh.vertices = std::move(kept);
  return merged;
}

// Step 2: faces with repeated corners or (near) zero area, and repeated faces.
void drop_bad_faces(TriangleMesh& mesh, double diag, RepairReport& report) {
  const double min_twice_area = 1e-14 * diag * diag;
  std::set<std::array<int, 3>> seen;
  std::vector<Face> kept;
  kept.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++report.degenerate_faces_dropped;
      continue;
    }
    const auto& a = mesh.vertices[f[0]];
    if ((mesh.vertices[f[1]] - a).cross(mesh.vertices[f[2]] - a).norm() <= min_twice_area) {
      ++report.degenerate_faces_dropped;
      continue;
    }
    std::array<int, 3> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) {
      ++report.duplicate_faces_dropped;
      continue;
    }
    kept.push_back(f);
  }
  mesh.faces = std::move(kept);
}

// Directed half-edges that have no opposite partner: the open boundary (with multiplicity for non-manifold edges).
std::vector<std::pair<int, int>> unpaired_half_edges(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> count;  // directed edge -> uses
  for (const auto& f : mesh.faces)
    for (int i = 0; i < 3; ++i) ++count[edge_key(f[i], f[(i + 1) % 3])];
  std::vector<std::pair<int, int>> open;
  for (const auto& f : mesh.faces)
    for (int i = 0; i < 3; ++i) {
      const int a = f[i], b = f[(i + 1) % 3];
      auto it = count.find(edge_key(a, b));
      if (it->second <= 0) continue;
      auto back = count.find(edge_key(b, a));
      if (back != count.end() && back->second > 0) {
        --it->second;  // pair one forward use with one backward use
        --back->second;
        continue;
      }
      --it->second;
      open.emplace_back(a, b);
    }
  return open;
}

// Step 3: a vertex that lies on the interior of an open edge splits the face that owns that edge.
std::size_t split_tjunctions(TriangleMesh& mesh, double tol) {
  std::size_t splits = 0;
  for (int pass = 0; pass < 4; ++pass) {
    const auto open = unpaired_half_edges(mesh);
    if (open.empty() || open.size() > 20000) break;  // a huge boundary is not a crack; leave it to hole filling
    std::set<int> boundary_vertices;
    for (auto [a, b] : open) {
      boundary_vertices.insert(a);
      boundary_vertices.insert(b);
    }
    // For every open edge, the boundary vertices on its interior, by parameter along the edge.
    std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> on_edge;
    for (auto [a, b] : open) {
      const Eigen::Vector3d pa = mesh.vertices[a], d = mesh.vertices[b] - pa;
      const double len2 = d.squaredNorm();
      for (int v : boundary_vertices) {
        if (v == a || v == b) continue;
        const double t = (mesh.vertices[v] - pa).dot(d) / len2;
        if (t <= 1e-9 || t >= 1 - 1e-9) continue;
        if ((pa + t * d - mesh.vertices[v]).norm() <= tol) on_edge[{a, b}].emplace_back(t, v);
      }
    }
    if (on_edge.empty()) break;
    std::vector<Face> faces;
    faces.reserve(mesh.faces.size() + on_edge.size() * 2);
    for (const auto& f : mesh.faces) {
      int split_side = -1;
      for (int i = 0; i < 3 && split_side < 0; ++i)
        if (on_edge.count({f[i], f[(i + 1) % 3]})) split_side = i;
      if (split_side < 0) {
        faces.push_back(f);
        continue;
      }
      const int a = f[split_side], b = f[(split_side + 1) % 3], c = f[(split_side + 2) % 3];
      auto points = on_edge[{a, b}];
      on_edge.erase({a, b});  // each open half-edge belongs to exactly one face
      std::sort(points.begin(), points.end());
      int prev = a;
      for (auto [t, v] : points) {
        faces.push_back({prev, v, c});
        prev = v;
        ++splits;
      }
      faces.push_back({prev, b, c});
    }
    mesh.faces = std::move(faces);
  }
  return splits;
}

// Caps one simple loop of open edges (given in hole order). Ear clipping in the loop's best-fit plane; a fan around
// a new centroid vertex when the projected loop is not simple or a diagonal would reuse an existing edge (the fan
// only adds edges to its new vertex, so it never makes an edge non-manifold).
void cap_loop(TriangleMesh& mesh, const std::vector<int>& loop, const std::unordered_map<std::uint64_t, int>& face_of,
              RepairReport& report) {
  double perimeter = 0;
  Eigen::Vector3d newell = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  std::set<std::uint64_t> loop_edges;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    const Eigen::Vector3d &p = mesh.vertices[a], &q = mesh.vertices[b];
    perimeter += (q - p).norm();
    newell += p.cross(q);
    centroid += p;
    loop_edges.insert(edge_key(std::min(a, b), std::max(a, b)));
  }
  centroid /= static_cast<double>(loop.size());
  std::vector<Face> cap;
  if (newell.norm() > 0) {
    const Eigen::Vector3d n = newell.normalized();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<Eigen::Vector2d> flat;
    for (int idx : loop) {
      const Eigen::Vector3d r = mesh.vertices[idx] - centroid;
      flat.emplace_back(r.dot(u), r.dot(v));
    }
    if (auto tris = detail::triangulate_polygon(flat))
      for (const auto& t : *tris) cap.push_back({loop[t[0]], loop[t[1]], loop[t[2]]});
    bool reuses_edge = false;
    for (const auto& t : cap)
      for (int i = 0; i < 3; ++i) {
        const int p = t[i], q = t[(i + 1) % 3];
        if (loop_edges.count(edge_key(std::min(p, q), std::max(p, q)))) continue;
        if (face_of.count(edge_key(p, q)) || face_of.count(edge_key(q, p))) reuses_edge = true;
      }
    if (reuses_edge) cap.clear();
  }
  if (cap.empty()) {
    const int c = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(centroid);
    for (std::size_t i = 0; i < loop.size(); ++i) cap.push_back({loop[i], loop[(i + 1) % loop.size()], c});
  }
  mesh.faces.insert(mesh.faces.end(), cap.begin(), cap.end());
  ++report.holes_filled;
  report.hole_triangles_added += cap.size();
  report.largest_hole_perimeter = std::max(report.largest_hole_perimeter, perimeter);
}

// A loop through one vertex twice (two holes touching at a corner) becomes several simple loops.
std::vector<std::vector<int>> split_at_repeated_vertices(std::vector<int> loop) {
  std::vector<std::vector<int>> simple;
  for (bool split = true; split;) {
    split = false;
    std::map<int, std::size_t> seen_at;
    for (std::size_t j = 0; j < loop.size() && !split; ++j) {
      const auto [it, fresh] = seen_at.emplace(loop[j], j);
      if (fresh) continue;
      const auto first = loop.begin() + static_cast<std::ptrdiff_t>(it->second);
      const auto last = loop.begin() + static_cast<std::ptrdiff_t>(j);
      simple.emplace_back(first, last);
      loop.erase(first, last);
      split = true;
    }
  }
  simple.push_back(std::move(loop));
  return simple;
}

// Step 4: trace loops of open edges and cap them.
void fill_holes(TriangleMesh& mesh, RepairReport& report) {
  const auto open = unpaired_half_edges(mesh);
  if (open.empty()) return;
  // Which face owns each directed edge; which directed edges are open.
  std::unordered_map<std::uint64_t, int> face_of;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int i = 0; i < 3; ++i) face_of[edge_key(mesh.faces[f][i], mesh.faces[f][(i + 1) % 3])] = static_cast<int>(f);
  std::set<std::uint64_t> open_set;
  for (auto [a, b] : open) open_set.insert(edge_key(a, b));
  auto before = [&](int f, int v) {  // the corner preceding v in face f
    const auto& t = mesh.faces[f];
    return t[0] == v ? t[2] : t[1] == v ? t[0] : t[1];
  };
  // The open edge that follows (a -> b) around the hole: walk the fan of faces around a, across paired edges, until
  // an open edge ending at a. Walking the fan (rather than taking any open edge at a) keeps two holes that touch at
  // one vertex apart.
  auto next_open = [&](int a, int b) -> std::optional<std::pair<int, int>> {
    int f = face_of.at(edge_key(a, b));
    for (int guard = 0; guard < 256; ++guard) {
      const int x = before(f, a);
      if (open_set.count(edge_key(x, a))) return std::make_pair(x, a);
      auto it = face_of.find(edge_key(a, x));
      if (it == face_of.end()) return std::nullopt;
      f = it->second;
    }
    return std::nullopt;
  };
  std::set<std::uint64_t> used;
  std::vector<std::vector<int>> loops;
  for (auto [a0, b0] : open) {
    if (used.count(edge_key(a0, b0))) continue;
    // The hole is traversed opposite to the faces around it, so caps come out oriented like their neighbours.
    std::vector<int> loop;
    std::vector<std::uint64_t> walked;
    bool closed_loop = false;
    int a = a0, b = b0;
    for (std::size_t guard = 0; guard <= open.size(); ++guard) {
      if (!used.insert(edge_key(a, b)).second) break;
      walked.push_back(edge_key(a, b));
      loop.push_back(b);
      const auto nxt = next_open(a, b);
      if (!nxt) break;
      if (nxt->first == a0 && nxt->second == b0) {
        closed_loop = true;
        break;
      }
      std::tie(a, b) = *nxt;
    }
    if (!closed_loop) {
      // Release the edges: the plain walk below may still close this hole.
      for (auto k : walked) used.erase(k);
      continue;
    }
    for (auto& simple : split_at_repeated_vertices(std::move(loop)))
      if (simple.size() >= 3) loops.push_back(std::move(simple));
  }
  // Holes the fan walk could not follow (it stops at non-manifold corners): chain the open edges left over, taking
  // any unused one at each vertex. The boundary graph is balanced (in = out at every vertex), so chains close.
  std::multimap<int, int> leftover;  // hole edge b -> a for each unused open half-edge a -> b
  for (auto [a, b] : open)
    if (!used.count(edge_key(a, b))) leftover.emplace(b, a);
  while (!leftover.empty()) {
    auto it = leftover.begin();
    const int start = it->first;
    std::vector<int> loop = {start};
    int cur = it->second;
    leftover.erase(it);
    bool closed_loop = true;
    while (cur != start) {
      loop.push_back(cur);
      auto nit = leftover.find(cur);
      if (nit == leftover.end()) {
        closed_loop = false;
        break;
      }
      cur = nit->second;
      leftover.erase(nit);
    }
    if (!closed_loop) continue;
    for (auto& simple : split_at_repeated_vertices(std::move(loop)))
      if (simple.size() >= 3) loops.push_back(std::move(simple));
  }
  for (const auto& loop : loops) cap_loop(mesh, loop, face_of, report);
}

// Where p lies against the closed surface `rays` casts on: the parity of its crossings along three slanted rays
// (slanted to miss the axis-aligned faces CAD parts are full of), by majority, so one grazing ray does not decide;
// `on` when a ray meets the surface within a few `step`s of p (shells touching there).
enum class Side { outside, inside, on };
Side side_of(const RayCaster& rays, const Eigen::Vector3d& p, double step, std::size_t faces) {
  static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
                                          Eigen::Vector3d(-0.6123, 0.3541, 0.7071).normalized(),
                                          Eigen::Vector3d(0.2357, -0.9428, 0.2357).normalized()};
  int odd = 0;
  for (const auto& dir : dirs) {
    int hits = 0;
    double t = 0;
    while (auto h = rays.first_hit(p, dir, t)) {
      if (h->distance < 4 * step) return Side::on;
      t = h->distance + step;
      if (static_cast<std::size_t>(++hits) > faces) break;  // a ray meets each face once: more is float round-off
    }
    odd += hits % 2;
  }
  return odd >= 2 ? Side::inside : Side::outside;
}

// Each shell's nesting depth: how many other shells wholly contain it (all its vertices inside, but those on both
// surfaces). A shell with some vertices inside another and some outside crosses it: orientation by nesting cannot make the pair one solid, and
// the pair is counted in `report.overlapping_shell_pairs`.
std::vector<int> nesting_depths(const TriangleMesh& mesh, const std::vector<std::vector<int>>& shells,
                                RepairReport& report) {
  const std::size_t n = shells.size();
  std::vector<int> depth(n, 0);
  if (n < 2) return depth;
  std::vector<Eigen::AlignedBox3d> boxes(n);
  std::vector<std::vector<int>> verts(n);
  for (std::size_t s = 0; s < n; ++s) {
    std::set<int> used;
    for (int f : shells[s])
      for (int v : mesh.faces[f]) used.insert(v);
    verts[s].assign(used.begin(), used.end());
    for (int v : verts[s]) boxes[s].extend(mesh.vertices[v]);
  }
  const double step = 1e-6 * mesh.bounding_box().diagonal().norm();  // past a hit, beyond Embree's float resolution
  std::vector<std::unique_ptr<TriangleMesh>> parts(n);
  std::vector<std::unique_ptr<RayCaster>> casters(n);
  std::set<std::pair<std::size_t, std::size_t>> crossing;
  for (std::size_t o = 0; o < n; ++o)
    for (std::size_t s = 0; s < n; ++s) {
      if (s == o || boxes[s].intersection(boxes[o]).isEmpty()) continue;
      if (!casters[o]) {
        parts[o] = std::make_unique<TriangleMesh>();
        parts[o]->vertices = mesh.vertices;
        for (int f : shells[o]) parts[o]->faces.push_back(mesh.faces[f]);
        casters[o] = std::make_unique<RayCaster>(*parts[o]);
      }
      std::size_t inside = 0, outside = 0;
      for (int v : verts[s]) {
        if (std::binary_search(verts[o].begin(), verts[o].end(), v)) continue;  // shared: on both surfaces
        const Side side = side_of(*casters[o], mesh.vertices[v], step, shells[o].size());
        inside += side == Side::inside ? 1 : 0;
        outside += side == Side::outside ? 1 : 0;
      }
      if (inside > 0 && outside == 0) ++depth[s];
      else if (inside > 0) crossing.insert({std::min(s, o), std::max(s, o)});
    }
  report.overlapping_shell_pairs = crossing.size();
  return depth;
}

// Step 5: consistent orientation within each shell, then (if `outward`) each shell outward, or inward for cavities.
void orient(TriangleMesh& mesh, RepairReport& report, bool outward) {
  const std::size_t nf = mesh.faces.size();
  std::unordered_map<std::uint64_t, std::vector<int>> faces_of_edge;  // undirected
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int a = mesh.faces[f][i], b = mesh.faces[f][(i + 1) % 3];
      faces_of_edge[edge_key(std::min(a, b), std::max(a, b))].push_back(static_cast<int>(f));
    }
  auto traverses = [&](int f, int a, int b) {
    const auto& t = mesh.faces[f];
    for (int i = 0; i < 3; ++i)
      if (t[i] == a && t[(i + 1) % 3] == b) return true;
    return false;
  };
  std::vector<int> shell(nf, -1);
  std::vector<std::vector<int>> shells;
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (shell[seed] >= 0) continue;
    const int id = static_cast<int>(shells.size());
    shells.emplace_back();
    std::deque<int> queue = {static_cast<int>(seed)};
    shell[seed] = id;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      shells[id].push_back(f);
      for (int i = 0; i < 3; ++i) {
        const int a = mesh.faces[f][i], b = mesh.faces[f][(i + 1) % 3];
        const auto& around = faces_of_edge[edge_key(std::min(a, b), std::max(a, b))];
        if (around.size() != 2) continue;  // orientation only propagates across manifold edges
        const int g = around[0] == f ? around[1] : around[0];
        if (shell[g] >= 0) continue;
        if (traverses(g, a, b)) {  // same direction as f: g is flipped relative to f
          std::swap(mesh.faces[g][1], mesh.faces[g][2]);
          ++report.faces_reoriented;
        }
        shell[g] = id;
        queue.push_back(g);
      }
    }
  }
  report.shells = shells.size();
  if (!outward) return;
  const std::vector<int> depth = nesting_depths(mesh, shells, report);
  for (std::size_t s = 0; s < shells.size(); ++s) {
    TriangleMesh part;
    part.vertices = mesh.vertices;
    for (int f : shells[s]) part.faces.push_back(mesh.faces[f]);
    const double vol = signed_volume(part);
    const bool want_positive = depth[s] % 2 == 0;
    if ((vol < 0) == want_positive && vol != 0) {
      for (int f : shells[s]) std::swap(mesh.faces[f][1], mesh.faces[f][2]);
      ++report.shells_turned_outward;
    }
  }
}

void drop_unused_vertices(TriangleMesh& mesh) {
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> kept;
  for (auto& f : mesh.faces)
    for (int& v : f) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(kept.size());
        kept.push_back(mesh.vertices[v]);
      }
      v = remap[v];
    }
  mesh.vertices = std::move(kept);
}

}  // namespace

TriangleMesh repair_mesh(TriangleMesh mesh, const RepairOptions& options, RepairReport& report) {
  report.input_vertices = mesh.vertices.size();
  report.input_triangles = mesh.faces.size();
  for (const auto& v : mesh.vertices) GLAB_ASSERT(v.allFinite());  // the loader rejects non-finite input
  const double diag = mesh.bounding_box().diagonal().norm();
  const double tol = options.weld_tolerance * diag;

  report.vertices_merged = weld_vertices(mesh, tol);
  {
    const EdgeCounts before = count_edges(mesh);
    report.open_edges_found = before.boundary_edges;
    report.nonmanifold_edges_found = before.nonmanifold_edges;
  }
  drop_bad_faces(mesh, diag, report);
  // Consistent winding first: a flipped face's edges would otherwise look open to the crack and hole repairs.
  orient(mesh, report, false);
  report.tjunctions_split = split_tjunctions(mesh, tol);
  if (options.fill_holes) fill_holes(mesh, report);
  drop_unused_vertices(mesh);
  orient(mesh, report, true);
  report.final_edges = count_edges(mesh);
  report.closed = report.final_edges.watertight();
  report.manifold = report.final_edges.closed_manifold();

  auto act = [&](std::size_t n, const std::string& what) {
    if (n) report.actions.push_back(std::to_string(n) + " " + what);
  };
  act(report.vertices_merged, "duplicate vertices merged");
  act(report.degenerate_faces_dropped, "degenerate faces dropped");
  act(report.duplicate_faces_dropped, "duplicate faces dropped");
  act(report.tjunctions_split, "T-junctions split");
  if (report.holes_filled)
    report.actions.push_back(std::to_string(report.holes_filled) + " holes filled with " +
                             std::to_string(report.hole_triangles_added) + " triangles (largest perimeter " +
                             mm(report.largest_hole_perimeter) + ")");
  act(report.faces_reoriented, "faces reoriented to match their neighbours");
  act(report.shells_turned_outward, "inside-out shells turned outward");
  if (report.overlapping_shell_pairs)
    report.warnings.push_back(std::to_string(report.overlapping_shell_pairs) +
                              " pairs of shells cross each other: the volume is their sum, not their union's, and "
                              "the part cannot be simulated; merge them into one solid");

  // What the file had, then what is true now: "not watertight" only for open edges, which a bow-tie (an edge of
  // four faces, watertight) is not.
  if (report.open_edges_found)
    report.warnings.push_back("mesh is not watertight: " + std::to_string(report.open_edges_found) + " open edges" +
                              (report.nonmanifold_edges_found
                                   ? ", and " + std::to_string(report.nonmanifold_edges_found) +
                                         " edges of more than two faces"
                                   : std::string()) +
                              (report.closed ? " (repaired: now closed)" : ""));
  else if (report.nonmanifold_edges_found && report.manifold)
    report.warnings.push_back(std::to_string(report.nonmanifold_edges_found) +
                              " edges were shared by more than two faces (repaired: now a 2-manifold)");
  if (!report.closed)
    report.warnings.push_back("mesh is still not closed after repair (" +
                              std::to_string(report.final_edges.boundary_edges) + " open, " +
                              std::to_string(report.final_edges.unbalanced_edges) +
                              " unbalanced edges): volume and inertia are approximate and it cannot be simulated");
  else if (!report.manifold)
    report.warnings.push_back(std::to_string(report.final_edges.nonmanifold_edges) +
                              " edges are shared by more than two faces (parts touching along an edge): the surface "
                              "is watertight and its volume exact, but it is not a 2-manifold");
  return mesh;
}

}  // namespace glab
