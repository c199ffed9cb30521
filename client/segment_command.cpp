#include "client/segment_command.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/fields/size_field.h"
#include "core/mesh/io.h"
#include "core/mesh/mesh_types.h"
#include "core/mesh/partition.h"
#include "core/mesh/repair.h"
#include "segmentation/classify.h"
#include "segmentation/repeats.h"
#include "segmentation/segment.h"

namespace dcquad::client {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// A colour per label: hues spread by the golden ratio, two saturation/value levels.
std::array<std::uint8_t, 3> label_colour(int label) {
  if (label < 0) return {128, 128, 128};
  const double h = std::fmod(0.13 + 0.6180339887498949 * label, 1.0) * 6;
  const double s = label % 2 ? 0.55 : 0.8, v = label % 3 == 2 ? 0.75 : 0.95;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    case 5: r = v; g = p; b = q; break;
    default: break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
  return {byte(r), byte(g), byte(b)};
}

template <class T>
void put(std::ostream& out, T value) {  // little-endian host (x86-64, arm64)
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.write(bytes, sizeof(T));
}

SegmentationMethod parse_method(const std::string& name) {
  if (name == "auto") return SegmentationMethod::kAuto;
  if (name == "features") return SegmentationMethod::kFeatures;
  if (name == "sdf") return SegmentationMethod::kSdf;
  throw Error(ErrorKind::kInvalidInput, "segment: unknown --method " + name + " (auto, features or sdf)");
}

std::vector<int> parse_group(const std::string& text) {
  std::vector<int> ids;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    int id = -1;
    try {
      id = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || id < 0)
      throw Error(ErrorKind::kInvalidInput, "segment: --merge expects submesh ids like 3,5,8; got " + text);
    ids.push_back(id);
  }
  if (ids.size() < 2) throw Error(ErrorKind::kInvalidInput, "segment: --merge needs at least two ids: " + text);
  return ids;
}

}  // namespace

void write_labelled_ply(const std::string& path, const IndexedMesh& mesh, const std::vector<int>& face_label) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorKind::kIo, "cannot open " + path + " for writing");
  out << "ply\nformat binary_little_endian 1.0\ncomment dcquad segment: one face colour per submesh\n"
      << "element vertex " << mesh.num_vertices() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << mesh.num_faces() << "\nproperty list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const auto& p : mesh.points) {
    put(out, p.x());
    put(out, p.y());
    put(out, p.z());
  }
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    put(out, static_cast<std::uint8_t>(mesh.face_degree(f)));
    for (std::uint32_t k = 0; k < mesh.face_degree(f); ++k) put(out, static_cast<std::int32_t>(mesh.face_begin(f)[k]));
    for (auto c : label_colour(f < face_label.size() ? face_label[f] : -1)) put(out, c);
  }
  if (!out) throw Error(ErrorKind::kIo, "cannot write " + path);
}

SegmentCommand::SegmentCommand(CLI::App& app) {
  command_ = app.add_subcommand("segment", "segment a triangle mesh into submeshes, classify them, find repeats");
  command_->add_option("input", input_, "input triangle mesh (.obj .off .ply .stl)")->required();
  command_->add_option("--out", output_, "the input with one face colour per submesh (binary .ply)")->required();
  command_->add_option("--report", report_, "write the segmentation report (JSON) here");
  command_->add_option("--method", method_, "auto (features for CAD-like input, SDF for organic), features, sdf")
      ->check(CLI::IsMember({"auto", "features", "sdf"}))
      ->capture_default_str();
  command_->add_option("--feature-angle", feature_angle_deg_, "dihedral angle of sharp edges, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  command_->add_option("--corner-angle", corner_angle_deg_, "boundary turn that makes a corner, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  command_->add_option("--target-quads", target_quads_, "quad count the size caps derive from (as remesh)")
      ->check(CLI::PositiveNumber);
  command_->add_flag("--keep-cylinders", keep_cylinders_, "keep annuli whole (open cylinders) instead of bisecting");
  command_->add_option("--merge", merge_, "merge these submesh ids (of a run without --merge), e.g. 3,5; repeatable");
  command_->add_flag("--quiet", quiet_, "print nothing on success");
}

int SegmentCommand::run() const {
  const auto t_total = Clock::now();
  nlohmann::json timings;
  auto t = Clock::now();
  const IndexedMesh input = read_mesh(input_);
  timings["load"] = ms_since(t);

  t = Clock::now();
  const RepairResult repaired = repair_mesh(input);
  const TriMesh mesh = to_trimesh(repaired.mesh);
  SizeFieldOptions size_options;
  size_options.target_quads = target_quads_;
  const double h = compute_size_field(repaired.mesh, size_options).edge_length;
  SegmentOptions options;  // the caps of remesh(): RemeshOptions' defaults
  options.method = parse_method(method_);
  options.features.feature_angle_deg = feature_angle_deg_;
  options.features.min_region_area = 0.5 * h * h;
  options.keep_cylinders = keep_cylinders_;  // every method, the proxy and the balance pass
  std::vector<std::vector<int>> merge_groups;
  for (const auto& group : merge_) merge_groups.push_back(parse_group(group));
  options.max_submesh_faces = 20000;
  options.max_submesh_area = 2500 * h * h;
  SegmentationResult seg = segment_mesh(mesh, options);
  if (!merge_groups.empty()) {  // ids of the run without --merge, i.e. of this result
    FeatureSegmentationOptions caps;
    caps.max_submesh_faces = options.max_submesh_faces;
    caps.max_submesh_area = options.max_submesh_area;
    caps.keep_cylinders = keep_cylinders_;
    seg.face_label = apply_merge_list(mesh, std::move(seg.face_label), merge_groups, caps).face_label;
  }
  PartitionOptions part_options;
  part_options.feature_angle_deg = feature_angle_deg_;
  part_options.corner_angle_deg = corner_angle_deg_;
  const Partition partition = build_partition(mesh, seg.face_label, part_options);
  timings["segment"] = ms_since(t);

  t = Clock::now();
  ClassifyOptions class_options;
  class_options.corner_angle_deg = corner_angle_deg_;
  const ClassificationResult classes = classify_submeshes(mesh, partition, class_options);
  timings["classify"] = ms_since(t);
  t = Clock::now();
  RepeatOptions repeat_options;
  repeat_options.corners = class_options;
  const RepeatResult repeats = find_repeats(mesh, partition, repeat_options);
  timings["repeats"] = ms_since(t);

  t = Clock::now();
  write_labelled_ply(output_, repaired.mesh, partition.face_label);
  nlohmann::json report;
  if (report_) {
    nlohmann::json repairs = nlohmann::json::array();
    for (const auto& r : repaired.repairs) repairs.push_back({{"kind", r.kind}, {"count", r.count}});
    report["input"] = {{"vertices", input.num_vertices()}, {"faces", input.num_faces()}, {"repairs", repairs}};
    report["method"] = {{"requested", method_},
                        {"used", segmentation_method_name(seg.method)},
                        {"reason", seg.method_reason}};
    nlohmann::json subs = nlohmann::json::array();
    for (std::size_t s = 0; s < partition.submeshes.size(); ++s) {
      const auto& shape = classes.submeshes[s];
      const int rep = repeats.representative[s];
      subs.push_back({{"id", s},
                      {"faces", partition.submeshes[s].faces.size()},
                      {"area", partition.submeshes[s].area},
                      {"class", submesh_class_name(submesh_class(shape.kind, rep >= 0))},
                      {"template", shape.kind == TemplateKind::kNone ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(template_kind_name(shape.kind))},
                      {"corners", shape.corners},
                      {"representative", rep >= 0 ? nlohmann::json(rep) : nlohmann::json(nullptr)}});
    }
    report["submeshes"] = subs;
    nlohmann::json curves = nlohmann::json::array();
    for (std::size_t c = 0; c < partition.curves.size(); ++c) {
      const auto& curve = partition.curves[c];
      curves.push_back({{"id", c},
                        {"submeshes", curve.submeshes},
                        {"length", curve.length},
                        {"closed", curve.closed},
                        {"feature", curve.feature},
                        {"ends", {curve.vertices.front(), curve.vertices.back()}}});
    }
    report["curves"] = curves;
  }
  timings["write"] = ms_since(t);
  timings["total"] = ms_since(t_total);
  if (report_) {
    report["timings_ms"] = timings;
    std::ofstream out(*report_);
    if (!out) throw Error(ErrorKind::kIo, "cannot open " + *report_ + " for writing");
    out << report.dump(2) << '\n';
    if (!out) throw Error(ErrorKind::kIo, "cannot write " + *report_);
  }
  if (!quiet_) {
    std::size_t repeated = 0;
    for (const auto& g : repeats.groups) repeated += g.instances.size() + 1;
    std::cout << "method:    " << segmentation_method_name(seg.method) << " (requested " << method_ << ")\n"
              << "submeshes: " << partition.submeshes.size() << " (" << classes.rectangles << " rectangles, "
              << classes.discs << " discs, " << classes.cylinders << " cylinders, " << classes.unmatched
              << " unmatched)\n"
              << "repeated:  " << repeats.groups.size() << " groups, " << repeated << " submeshes\n"
              << "curves:    " << partition.curves.size() << "\n"
              << "output:    " << output_ << "\n";
    if (report_) std::cout << "report:    " << *report_ << "\n";
  }
  return 0;
}

}  // namespace dcquad::client
