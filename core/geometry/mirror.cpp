#include "core/geometry/mirror.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/metrics/quality.h"
#include "core/mesh/edge_key.h"

namespace dcquad {
namespace {

IndexedMesh reflected(const IndexedMesh& mesh, const MirrorPlane& plane) {
  IndexedMesh out;
  out.points.reserve(mesh.points.size());
  for (const Vec3& p : mesh.points) out.points.push_back(plane.reflect(p));
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    std::vector<std::uint32_t> face(v, v + mesh.face_degree(f));
    std::reverse(face.begin(), face.end());
    out.add_face(face.begin(), face.end());
  }
  return out;
}

}  // namespace

ReflectionDistance reflection_distance(const IndexedMesh& mesh, const MirrorPlane& plane, std::size_t samples) {
  QualityOptions options;
  options.hausdorff_samples = std::max<std::size_t>(samples, 1000);
  const QualityReport q = compute_quality(reflected(mesh, plane), &mesh, options);
  if (!q.hausdorff || !q.mean_distance)
    throw Error(ErrorKind::kInvalidInput, "symmetry: the mesh has no face of positive area");
  return {*q.mean_distance, *q.hausdorff};
}

std::vector<MirrorCandidate> detect_mirror_plane(const IndexedMesh& mesh, std::size_t samples) {
  // Area centroid and second moment of the (fan-triangulated) surface.
  double area = 0;
  Vec3 centroid = Vec3::Zero();
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    for (std::uint32_t k = 1; k + 1 < mesh.face_degree(f); ++k) {
      const Vec3 &a = mesh.points[v[0]], &b = mesh.points[v[k]], &c = mesh.points[v[k + 1]];
      const double A = (b - a).cross(c - a).norm() / 2;
      if (!(A > 0)) continue;
      area += A;
      centroid += A * (a + b + c) / 3;
      // The exact second moment of a triangle: A/12 (sum p p^T + (sum p)(sum p)^T).
      const Vec3 s = a + b + c;
      moment += A / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  if (!(area > 0)) throw Error(ErrorKind::kInvalidInput, "symmetry: the mesh has no face of positive area");
  centroid /= area;
  const Eigen::Matrix3d covariance = moment / area - centroid * centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  std::vector<MirrorCandidate> out;
  for (int i = 2; i >= 0; --i) {
    Vec3 n = eig.eigenvectors().col(i).normalized();
    int big = 0;
    n.cwiseAbs().maxCoeff(&big);
    if (n[big] < 0) n = -n;  // a canonical sign: the largest component positive
    MirrorCandidate c;
    c.plane = {n, n.dot(centroid)};
    c.distance = reflection_distance(mesh, c.plane, samples);
    out.push_back(c);
  }
  std::stable_sort(out.begin(), out.end(), [](const MirrorCandidate& x, const MirrorCandidate& y) {
    return x.distance.mean < y.distance.mean;
  });
  return out;
}

IndexedMesh cut_at_plane(const IndexedMesh& triangles, const MirrorPlane& plane, double snap) {
  std::vector<Vec3> points = triangles.points;
  std::vector<double> s(points.size());
  bool negative = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    s[i] = plane.signed_distance(points[i]);
    if (std::abs(s[i]) <= snap) {
      points[i] -= s[i] * plane.normal;
      s[i] = 0;
    }
  }
  std::unordered_map<std::uint64_t, std::uint32_t> crossing;  // edge -> its vertex on the plane
  const auto on_plane = [&](std::uint32_t a, std::uint32_t b) {
    const auto [it, fresh] = crossing.try_emplace(edge_key(a, b), static_cast<std::uint32_t>(points.size()));
    if (fresh) {
      // From the lower index, so that both triangles of the edge get the same point.
      const std::uint32_t u = std::min(a, b), w = std::max(a, b);
      const double t = s[u] / (s[u] - s[w]);
      Vec3 p = points[u] + t * (points[w] - points[u]);
      p -= plane.signed_distance(p) * plane.normal;
      points.push_back(p);
      s.push_back(0);
    }
    return it->second;
  };
  IndexedMesh half;
  std::vector<std::uint32_t> polygon;
  for (std::size_t f = 0; f < triangles.num_faces(); ++f) {
    if (triangles.face_degree(f) != 3)
      throw Error(ErrorKind::kInvalidInput, "symmetry cut: face " + std::to_string(f) + " is not a triangle");
    const std::uint32_t* v = triangles.face_begin(f);
    bool any_positive = false;
    for (int k = 0; k < 3; ++k) {
      any_positive = any_positive || s[v[k]] > 0;
      negative = negative || s[v[k]] < 0;
    }
    if (!any_positive) continue;
    // Sutherland-Hodgman against s >= 0.
    polygon.clear();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      if (s[a] >= 0) polygon.push_back(a);
      if ((s[a] > 0 && s[b] < 0) || (s[a] < 0 && s[b] > 0)) polygon.push_back(on_plane(a, b));
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) half.add_face({polygon[0], polygon[k], polygon[k + 1]});
  }
  if (half.num_faces() == 0)
    throw Error(ErrorKind::kInvalidInput, "symmetry cut: nothing of the mesh is on the positive side of the plane");
  if (!negative)
    throw Error(ErrorKind::kTopology, "symmetry cut: the plane does not cut the mesh (all of it is on one side)");
  // Compact: drop the vertices no triangle uses, keep the order.
  std::vector<std::uint32_t> remap(points.size(), UINT32_MAX);
  for (const std::uint32_t w : half.face_vertices) remap[w] = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = static_cast<std::uint32_t>(half.points.size());
      half.points.push_back(points[i]);
    }
  for (std::uint32_t& w : half.face_vertices) w = remap[w];
  return half;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> open_edges_on_plane(const IndexedMesh& mesh, const MirrorPlane& plane,
                                                                         double tolerance) {
  std::unordered_map<std::uint64_t, int> uses;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::uint32_t* v = mesh.face_begin(f);
    const std::uint32_t n = mesh.face_degree(f);
    for (std::uint32_t k = 0; k < n; ++k) ++uses[edge_key(v[k], v[(k + 1) % n])];
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [key, count] : uses) {
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xFFFFFFFFu);
    if (count == 1 && std::abs(plane.signed_distance(mesh.points[a])) <= tolerance &&
        std::abs(plane.signed_distance(mesh.points[b])) <= tolerance)
      out.emplace_back(a, b);
  }
  std::sort(out.begin(), out.end());
  return out;
}

MirroredMesh mirror_and_glue(const IndexedMesh& half, const MirrorPlane& plane, double tolerance) {
  // The open edges on the plane are the seam.
  MirroredMesh out;
  std::vector<char> seam(half.points.size(), 0);
  for (const auto& [a, b] : open_edges_on_plane(half, plane, tolerance)) {
    seam[a] = seam[b] = 1;
    ++out.seam_edges;
  }
  out.mesh.points = half.points;
  out.source.resize(half.points.size());
  std::vector<std::uint32_t> mirror(half.points.size());
  for (std::uint32_t i = 0; i < half.points.size(); ++i) {
    out.source[i] = i;
    if (seam[i]) {
      out.mesh.points[i] -= plane.signed_distance(half.points[i]) * plane.normal;
      mirror[i] = i;
      ++out.seam_vertices;
    }
  }
  for (std::uint32_t i = 0; i < half.points.size(); ++i) {
    if (seam[i]) continue;
    mirror[i] = static_cast<std::uint32_t>(out.mesh.points.size());
    out.mesh.points.push_back(plane.reflect(half.points[i]));
    out.source.push_back(i);
  }
  std::vector<std::uint32_t> face;
  for (int side = 0; side < 2; ++side)
    for (std::size_t f = 0; f < half.num_faces(); ++f) {
      const std::uint32_t* v = half.face_begin(f);
      face.assign(v, v + half.face_degree(f));
      if (side == 1) {
        for (std::uint32_t& w : face) w = mirror[w];
        std::reverse(face.begin(), face.end());
      }
      out.mesh.add_face(face.begin(), face.end());
      out.face_source.push_back(static_cast<std::uint32_t>(f));
    }
  return out;
}

}  // namespace dcquad
