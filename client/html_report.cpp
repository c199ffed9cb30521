#include "client/html_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <fstream>
#include <unordered_map>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include "client/viewer_bundle.h"
#include "core/error.h"
#include "core/geometry/quad_shape.h"

namespace dcquad::client {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The binary blob: typed arrays appended at 4-byte aligned offsets, described in meta.sections.
class Blob {
 public:
  template <class T>
  void add(const std::string& name, const char* type, const std::vector<T>& values) {
    static_assert(sizeof(T) == 4, "sections hold 4-byte elements");
    bytes_.resize((bytes_.size() + 3) / 4 * 4, 0);
    sections_[name] = {{"type", type}, {"offset", bytes_.size()}, {"count", values.size()}};
    const auto* p = reinterpret_cast<const unsigned char*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }
  const nlohmann::json& sections() const { return sections_; }

 private:
  std::vector<unsigned char> bytes_;
  nlohmann::json sections_ = nlohmann::json::object();
};

std::vector<unsigned char> deflate_bytes(const std::vector<unsigned char>& in) {
  uLongf size = compressBound(static_cast<uLong>(in.size()));
  std::vector<unsigned char> out(size);
  if (compress2(out.data(), &size, in.data(), static_cast<uLong>(in.size()), 6) != Z_OK)
    throw Error(ErrorKind::kInternal, "html report: zlib compression failed");
  out.resize(size);
  return out;
}

std::string base64(const std::vector<unsigned char>& in) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (i < in.size()) {
    const unsigned v = (in[i] << 16) | (i + 1 < in.size() ? in[i + 1] << 8 : 0);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < in.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::vector<float> positions(const IndexedMesh& mesh) {
  std::vector<float> out;
  out.reserve(3 * mesh.num_vertices());
  for (const auto& p : mesh.points)
    for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(p[k]));
  return out;
}

// Fan triangulation of every face of degree >= 3.
std::vector<std::uint32_t> triangles(const IndexedMesh& mesh) {
  std::vector<std::uint32_t> out;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto* v = mesh.face_begin(f);
    for (std::uint32_t k = 1; k + 1 < mesh.face_degree(f); ++k) out.insert(out.end(), {v[0], v[k], v[k + 1]});
  }
  return out;
}

struct Proxy {
  std::vector<float> pos;
  std::vector<std::uint32_t> tris;
};

// Vertex clustering on a uniform grid, coarsened until at most `budget` triangles remain.
Proxy decimate(const IndexedMesh& mesh, const std::vector<std::uint32_t>& tris, std::size_t budget) {
  Vec3 lo = mesh.points.front(), hi = lo;
  for (const auto& p : mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double area = 0;
  for (std::size_t t = 0; t < tris.size(); t += 3)
    area += 0.5 * (mesh.points[tris[t + 1]] - mesh.points[tris[t]]).cross(mesh.points[tris[t + 2]] - mesh.points[tris[t]]).norm();
  double cell = std::sqrt(std::max(area, 1e-30) / (0.5 * static_cast<double>(budget)));
  for (;;) {
    Proxy proxy;
    std::unordered_map<std::uint64_t, std::uint32_t> cluster;
    std::vector<Vec3> sum;
    std::vector<double> weight;
    std::vector<std::uint32_t> of(mesh.num_vertices());
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
      const Vec3 q = (mesh.points[v] - lo) / cell;
      const auto key = (static_cast<std::uint64_t>(q.x()) << 42) | (static_cast<std::uint64_t>(q.y()) << 21) |
                       static_cast<std::uint64_t>(q.z());
      auto [it, inserted] = cluster.emplace(key, static_cast<std::uint32_t>(sum.size()));
      if (inserted) {
        sum.push_back(Vec3::Zero());
        weight.push_back(0);
      }
      sum[it->second] += mesh.points[v];
      weight[it->second] += 1;
      of[v] = it->second;
    }
    for (std::size_t t = 0; t < tris.size(); t += 3) {
      const std::uint32_t a = of[tris[t]], b = of[tris[t + 1]], c = of[tris[t + 2]];
      if (a != b && b != c && a != c) proxy.tris.insert(proxy.tris.end(), {a, b, c});
    }
    if (proxy.tris.size() / 3 <= budget) {
      for (std::size_t i = 0; i < sum.size(); ++i)
        for (int k = 0; k < 3; ++k) proxy.pos.push_back(static_cast<float>(sum[i][k] / weight[i]));
      return proxy;
    }
    cell *= 1.25;
  }
}

// Per-quad figures and the histograms, from the full output mesh.
struct QuadFigures {
  std::vector<float> sj, deviation;  // #F: scaled Jacobian; max |corner angle - 90| (degrees)
  std::vector<std::uint32_t> singular, singular_valence;
  std::array<std::size_t, 40> sj_hist{};      // bins of 0.05 over [-1, 1]
  std::array<std::size_t, 72> angle_hist{};   // bins of 5 degrees over [0, 360)
  std::array<std::size_t, 13> valence_hist{};  // interior vertices; last bin: this or more
};

QuadFigures quad_figures(const IndexedMesh& mesh) {
  QuadFigures q;
  const std::size_t nf = mesh.num_faces(), nv = mesh.num_vertices();
  for (std::size_t f = 0; f < nf; ++f) {
    const auto* v = mesh.face_begin(f);
    const Vec3 p[4] = {mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]};
    const double sj = quad_scaled_jacobian(p[0], p[1], p[2], p[3]);
    q.sj.push_back(static_cast<float>(sj));
    ++q.sj_hist[std::clamp(static_cast<int>(std::floor((sj + 1) / 0.05)), 0, 39)];
    Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    if (n.norm() > 0) n.normalize();
    double dev = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 e_next = p[(k + 1) % 4] - p[k], e_prev = p[(k + 3) % 4] - p[k];
      double angle = 0;
      if (e_next.norm() > 0 && e_prev.norm() > 0) {
        angle = std::acos(std::clamp(e_next.normalized().dot(e_prev.normalized()), -1.0, 1.0)) * 180 / kPi;
        if (e_next.cross(e_prev).dot(n) < 0) angle = 360 - angle;
      }
      dev = std::max(dev, std::abs(angle - 90));
      ++q.angle_hist[std::clamp(static_cast<int>(angle / 5), 0, 71)];
    }
    q.deviation.push_back(static_cast<float>(dev));
  }
  // Valence = distinct neighbours; boundary vertices (on an edge used once) are not interior.
  std::vector<std::uint64_t> edges;
  edges.reserve(4 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto* v = mesh.face_begin(f);
    for (int k = 0; k < 4; ++k) {
      const std::uint64_t a = v[k], b = v[(k + 1) % 4];
      edges.push_back((std::min(a, b) << 32) | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint32_t> valence(nv, 0);
  std::vector<char> boundary(nv, 0), used(nv, 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const auto a = static_cast<std::uint32_t>(edges[i] >> 32), b = static_cast<std::uint32_t>(edges[i] & 0xffffffffu);
    ++valence[a];
    ++valence[b];
    used[a] = used[b] = 1;
    if (j - i != 2) boundary[a] = boundary[b] = 1;  // boundary or non-manifold edge
    i = j;
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!used[v] || boundary[v]) continue;
    ++q.valence_hist[std::min<std::size_t>(valence[v], q.valence_hist.size() - 1)];
    if (valence[v] != 4) {
      q.singular.push_back(v);
      q.singular_valence.push_back(valence[v]);
    }
  }
  return q;
}

template <std::size_t N>
nlohmann::json to_json(const std::array<std::size_t, N>& a) {
  return nlohmann::json(std::vector<std::size_t>(a.begin(), a.end()));
}

// Text safe inside <script>: no "</script" (any case) can close the element. "<\/" reads as "</"
// in JSON and in JavaScript strings, templates and regular expressions.
std::string script_safe(std::string s) {
  for (std::size_t i = 0; (i = s.find("</", i)) != std::string::npos; i += 3) {
    std::string word = s.substr(i + 2, 6);
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
    if (word == "script") s.replace(i, 2, "<\\/");
  }
  return s;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

constexpr const char* kStyle = R"css(
*{box-sizing:border-box}html,body{margin:0;height:100%;font:13px/1.35 system-ui,-apple-system,"Segoe UI",sans-serif;color:#1d2430;background:#fff}
#app{display:grid;grid-template-columns:minmax(0,1fr) 390px;grid-template-rows:auto minmax(0,1fr);height:100vh}
header{grid-column:1/3;display:flex;gap:14px;align-items:center;padding:6px 10px;border-bottom:1px solid #d8dce3;flex-wrap:wrap}
header h1{font-size:15px;margin:0 8px 0 0}#modes button{font:inherit;border:1px solid #b9c0cc;background:#f7f8fa;border-radius:4px;padding:3px 8px;margin-right:3px;cursor:pointer}
#modes button.on{background:#2b5aa0;color:#fff;border-color:#2b5aa0}label{user-select:none;margin-right:8px}
#stage{position:relative;min-height:0}#view{position:absolute;inset:0}#legend{position:absolute;left:10px;bottom:10px;background:rgba(255,255,255,.9);padding:6px 8px;border-radius:4px;max-width:300px}
#pick{position:absolute;right:10px;top:10px;background:rgba(255,255,255,.92);padding:4px 8px;border-radius:4px;min-width:190px}
aside{overflow:auto;border-left:1px solid #d8dce3;padding:0 10px 20px}h2{font-size:13px;margin:14px 0 4px;color:#2b5aa0}.sub{color:#778;font-weight:normal}
table{border-collapse:collapse;width:100%}.kv th{text-align:left;font-weight:normal;color:#556;padding:1px 6px 1px 0;white-space:nowrap;vertical-align:top}.kv td{padding:1px 0}
.grid th,.grid td{padding:1px 4px;border-bottom:1px solid #eceef2;text-align:left;white-space:nowrap}.grid thead th{position:sticky;top:0;background:#fff}.grid tr.flag{background:#fde3df}.grid tr[data-sub]{cursor:pointer}
.scroll{max-height:320px;overflow:auto}.sw{display:inline-block;width:10px;height:10px;border-radius:2px;margin-right:4px;vertical-align:-1px}.lg{margin-right:8px;white-space:nowrap}
.bar{display:inline-block;height:8px;background:#4a7fc1;vertical-align:0}.note{color:#8a4b00;margin:4px 0}.grad{height:10px;border-radius:2px}.gl{display:flex;justify-content:space-between;color:#556}
.hist svg text{font-size:9px;fill:#556}.htitle{color:#556;margin-top:6px}
#tip{position:fixed;display:none;pointer-events:none;background:#1d2430;color:#fff;padding:4px 7px;border-radius:4px;font-size:12px;z-index:9}
)css";

}  // namespace

std::string render_html_report(const HtmlReportInput& in, const HtmlReportOptions& options) {
  if (!in.output) throw Error(ErrorKind::kInvalidInput, "html report: no output mesh");
  const IndexedMesh& out = *in.output;
  for (std::size_t f = 0; f < out.num_faces(); ++f)
    if (out.face_degree(f) != 4) throw Error(ErrorKind::kInvalidInput, "html report: the output mesh must be all-quad");
  for (auto v : out.face_vertices)
    if (v >= out.num_vertices()) throw Error(ErrorKind::kInvalidInput, "html report: face index out of range");
  if (!in.face_submesh.empty() && in.face_submesh.size() != out.num_faces())
    throw Error(ErrorKind::kInvalidInput, "html report: face_submesh does not match the output faces");

  Blob blob;
  blob.add("out_pos", "f32", positions(out));
  blob.add("out_quads", "u32", out.face_vertices);
  blob.add("out_sub", "i32", in.face_submesh.empty() ? std::vector<int>(out.num_faces(), -1) : in.face_submesh);
  const QuadFigures figures = quad_figures(out);
  blob.add("out_sj", "f32", figures.sj);
  blob.add("out_dev", "f32", figures.deviation);
  blob.add("sing_ids", "u32", figures.singular);
  blob.add("sing_val", "u32", figures.singular_valence);
  std::vector<std::uint32_t> curve_off{0}, curve_verts;
  for (const auto& c : in.curves) {
    for (auto v : c)
      if (v >= out.num_vertices()) throw Error(ErrorKind::kInvalidInput, "html report: curve vertex out of range");
    curve_verts.insert(curve_verts.end(), c.begin(), c.end());
    curve_off.push_back(static_cast<std::uint32_t>(curve_verts.size()));
  }
  blob.add("curve_off", "u32", curve_off);
  blob.add("curve_verts", "u32", curve_verts);

  nlohmann::json meta;
  meta["title"] = in.title;
  meta["report"] = in.report ? *in.report : nlohmann::json(nullptr);
  meta["output"] = {{"vertices", out.num_vertices()}, {"quads", out.num_faces()}};
  meta["input"] = nullptr;
  if (in.input && in.input->num_faces() > 0) {
    const std::vector<std::uint32_t> tris = triangles(*in.input);
    const bool decimated = tris.size() / 3 > options.max_input_faces;
    Proxy proxy = decimated ? decimate(*in.input, tris, options.max_input_faces) : Proxy{positions(*in.input), tris};
    meta["input"] = {{"vertices", in.input->num_vertices()},
                     {"faces", in.input->num_faces()},
                     {"displayed_faces", proxy.tris.size() / 3},
                     {"decimated", decimated}};
    blob.add("in_pos", "f32", proxy.pos);
    blob.add("in_tris", "u32", proxy.tris);
  }
  meta["histograms"] = {{"sj", to_json(figures.sj_hist)},
                        {"corner_angle", to_json(figures.angle_hist)},
                        {"valence", to_json(figures.valence_hist)}};
  meta["sections"] = blob.sections();
  meta["blob_bytes"] = blob.bytes().size();

  std::string html;
  const std::string data = base64(deflate_bytes(blob.bytes()));
  html.reserve(data.size() + kViewerBundleSize + 16384);
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"generator\" content=\"dcquad\">\n";
  html += "<title>" + html_escape(in.title) + "</title>\n<style>" + std::string(kStyle) + "</style></head>\n<body>\n";
  html += "<div id=\"app\"><header><h1 id=\"title\">" + html_escape(in.title) +
          " (loading…)</h1><div id=\"modes\"></div><div><label><input type=\"checkbox\" id=\"t-wire\">wireframe</label>"
          "<label><input type=\"checkbox\" id=\"t-curves\">curves</label>"
          "<label><input type=\"checkbox\" id=\"t-sing\">singularities</label></div></header>\n"
          "<div id=\"stage\"><div id=\"view\"></div><div id=\"legend\"></div><div id=\"pick\"></div></div>\n"
          "<aside id=\"panels\"></aside></div><div id=\"tip\"></div>\n";
  html += "<script id=\"dcquad-meta\" type=\"application/json\">" + script_safe(meta.dump()) + "</script>\n";
  html += "<script id=\"dcquad-data\" type=\"application/octet-stream\">" + data + "</script>\n<script>";
  html += script_safe(std::string(kViewerBundle, kViewerBundleSize));
  html += "</script>\n</body></html>\n";
  return html;
}

void write_html_report(const std::string& path, const HtmlReportInput& input, const HtmlReportOptions& options) {
  const std::string html = render_html_report(input, options);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorKind::kIo, "cannot open " + path + " for writing");
  out.write(html.data(), static_cast<std::streamsize>(html.size()));
  if (!out) throw Error(ErrorKind::kIo, "cannot write " + path);
}

}  // namespace dcquad::client
