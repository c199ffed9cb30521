// dcquad — command-line client.
//   dcquad remesh IN OUT [--target-quads N] [--threads T] [--seed S] [--report R.json]
//                 [--smooth-iterations K] [--feature-angle D] [--quiet]
//                 [--placement linf|isotropic] [--linf-k K] [--quad-dominant] [--templates on|off]
//                 [--unmatched blossom|wave]
//                 [--size-field uniform|curvature|density] [--points-per-circle NP] [--size-ratio R]
//                 [--density FILE] [--anisotropic] [--symmetry none|auto|A,B,C,D]
//                 [--reuse PREVIOUS_REPORT.json] [--cache-dir DIR | --no-cache] [--cache-size-mb M]
//   dcquad metrics MESH [--ref INPUT] [--json]
//   dcquad segment IN --out SEG.ply [--report R.json] [--method auto|features|sdf] (client/segment_command.h)
//   dcquad hexmesh IN OUT.msh [--size H] [--threads T] [--report R.json] (client/hexmesh_command.h)
//   dcquad remesh IN OUT --html R.html; dcquad view OUT [--ref IN] [--report R.json] --html R.html
//   dcquad --version
//   remote mode (client/remote/cli_commands.h): dcquad remesh IN OUT --server ADDR [...]
//                 [--reuse PREVIOUS_REPORT.json | --reuse-job ID],
//   dcquad jobs, dcquad attach ID [OUT], dcquad cancel ID
// Exit codes: 0 success, 1 usage error, 2 invalid input, 3 topology refused, 4 resource limit,
// 5 internal or solver failure, 6 cancelled, 7 I/O error, 8 server unreachable or auth refused.

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "client/html_report.h"
#include "client/segment_command.h"
#include "client/hexmesh_command.h"
#include "core/error.h"
#include "core/mesh/io.h"
#include "core/metrics/quality.h"
#include "core/metrics/quality_json.h"
#include "core/pipeline/remesh.h"
#ifdef DCQUAD_REMOTE
#include "client/remote/cli_commands.h"
#endif

namespace {

int exit_code(dcquad::ErrorKind kind) {
  switch (kind) {
    case dcquad::ErrorKind::kInvalidInput: return 2;
    case dcquad::ErrorKind::kTopology: return 3;
    case dcquad::ErrorKind::kResourceExhausted: return 4;
    case dcquad::ErrorKind::kSolver:
    case dcquad::ErrorKind::kInternal: return 5;
    case dcquad::ErrorKind::kCancelled: return 6;
    case dcquad::ErrorKind::kIo: return 7;
  }
  return 5;
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot open " + path + " for writing");
  out << j.dump(2) << '\n';
  if (!out) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot write " + path);
}

std::string file_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

// Incremental re-meshing flags: where the result cache lives, and the previous run's report.
struct CacheFlags {
  std::optional<std::string> cache_dir;  // unset: $XDG_CACHE_HOME/dcquad or ~/.cache/dcquad
  bool no_cache = false;
  double cache_size_mb = 1024;
  std::optional<std::string> reuse_report;
};

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot open " + path);
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::exception& e) {
    throw dcquad::Error(dcquad::ErrorKind::kInvalidInput, path + ": " + e.what());
  }
}

// Fills options.cache and options.reuse. A default cache directory that cannot be created only
// turns the cache off (with a warning); an explicit one is an error.
void apply_cache_flags(const CacheFlags& flags, dcquad::RemeshOptions& options) {
  if (flags.reuse_report) options.reuse = dcquad::previous_run_from_json(read_json_file(*flags.reuse_report));
  if (flags.no_cache) return;
  std::optional<std::string> dir = flags.cache_dir;
  if (!dir) {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
      dir = std::string(xdg) + "/dcquad";
    else if (const char* home = std::getenv("HOME"); home && *home)
      dir = std::string(home) + "/.cache/dcquad";
  }
  if (!dir) return;
  dcquad::ResultCacheOptions cache_options;
  cache_options.directory = *dir;
  cache_options.max_bytes = static_cast<std::uint64_t>(flags.cache_size_mb * 1024 * 1024);
  try {
    options.cache = std::make_shared<dcquad::ResultCache>(cache_options);
  } catch (const dcquad::Error& e) {
    if (flags.cache_dir || flags.reuse_report) throw;
    std::cerr << "dcquad: warning: result cache off: " << e.what() << '\n';
  }
}

int run_remesh(const std::string& in, const std::string& out, const dcquad::RemeshOptions& options,
               const std::optional<std::string>& report_path, const std::optional<std::string>& html_path,
               bool quiet) {
  auto logger = spdlog::stderr_color_mt("dcquad");
  logger->set_pattern("%^[%l]%$ %v");
  dcquad::RunContext context;
  context.log = [logger](dcquad::LogLevel level, const std::string& text) {
    logger->log(level == dcquad::LogLevel::kWarning ? spdlog::level::warn
                : level == dcquad::LogLevel::kInfo  ? spdlog::level::info
                                                    : spdlog::level::debug,
                text);
  };
  if (quiet) logger->set_level(spdlog::level::warn);
  const dcquad::RemeshResult result = dcquad::remesh_file(in, out, options, context);
  const auto& r = result.report;
  for (const auto& s : r.submeshes)
    if (s.fallback) logger->warn("submesh {}: {}", s.id, *s.fallback);
  if (report_path) write_json_file(*report_path, dcquad::report_to_json(r));
  if (html_path) {
    const dcquad::IndexedMesh input = dcquad::read_mesh(in);
    const nlohmann::json report_json = dcquad::report_to_json(r);
    dcquad::client::HtmlReportInput page{&result.mesh, &input, &report_json, result.face_submesh,
                                         result.curve_vertices, "dcquad: " + file_name(in)};
    dcquad::client::write_html_report(*html_path, page);
  }
  std::cout << "input:   " << r.input_vertices << " vertices, " << r.input_faces << " faces";
  for (const auto& rep : r.repairs) std::cout << "; repaired " << rep.kind << ": " << rep.count;
  std::cout << "\nsplit:   " << r.submeshes.size() << " submeshes, " << r.curves.size() << " curves, "
            << r.threads << " threads\n";
  std::cout << "time:    " << r.timings_ms.total << " ms (segment " << r.timings_ms.segment << ", stitch "
            << r.timings_ms.stitch << ", quadrangulate " << r.timings_ms.quadrangulate << ", merge "
            << r.timings_ms.merge << ", smooth " << r.timings_ms.smooth << ")\n";
  if (r.reuse.requested) {
    std::cout << "reuse:   " << r.reuse.reused << " of " << r.submeshes.size() << " submeshes reused, "
              << r.reuse.remeshed << " re-meshed (" << r.reuse.released << " released); segmentation "
              << r.reuse.segmentation;
    if (r.reuse.segmentation != "full")
      std::cout << " (" << r.reuse.kept_submeshes << " submeshes kept, " << r.reuse.changed_faces << " faces changed)";
    std::cout << '\n';
  }
  if (r.symmetry)
    std::cout << "mirror:  plane " << r.symmetry->plane[0] << "," << r.symmetry->plane[1] << "," << r.symmetry->plane[2]
              << "," << r.symmetry->plane[3] << " (" << r.symmetry->source << "); input to its reflection "
              << 100 * r.symmetry->input_mean_distance << "% of the diagonal (mean), output "
              << 100 * r.symmetry->output_hausdorff << "% (Hausdorff); " << r.symmetry->seam_edges
              << " seam edges\n";
  std::cout << "output:  " << out << "\n";
  if (r.quality) std::cout << dcquad::quality_to_text(*r.quality);
  return 0;
}

int run_metrics(const std::string& path, const std::optional<std::string>& ref, bool json) {
  const dcquad::IndexedMesh mesh = dcquad::read_mesh(path);
  std::optional<dcquad::IndexedMesh> reference;
  if (ref) reference = dcquad::read_mesh(*ref);
  const auto q = dcquad::compute_quality(mesh, reference ? &*reference : nullptr);
  if (json)
    std::cout << dcquad::quality_to_json(q).dump(2) << '\n';
  else
    std::cout << dcquad::quality_to_text(q);
  return 0;
}

int run_view(const std::string& path, const std::optional<std::string>& ref,
             const std::optional<std::string>& report_path, const std::string& html_path) {
  const dcquad::IndexedMesh mesh = dcquad::read_mesh(path);
  std::optional<dcquad::IndexedMesh> reference;
  if (ref) reference = dcquad::read_mesh(*ref);
  std::optional<nlohmann::json> report;
  if (report_path) {
    std::ifstream file(*report_path);
    if (!file) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot open " + *report_path);
    try {
      report = nlohmann::json::parse(file);
    } catch (const nlohmann::json::exception& e) {
      throw dcquad::Error(dcquad::ErrorKind::kInvalidInput, *report_path + ": " + e.what());
    }
  }
  dcquad::client::HtmlReportInput page;
  page.output = &mesh;
  page.input = reference ? &*reference : nullptr;
  page.report = report ? &*report : nullptr;
  page.title = "dcquad: " + file_name(path);
  dcquad::client::write_html_report(html_path, page);
  std::cout << "html:    " << html_path << "\n";
  return 0;
}

// --symmetry none|auto|a,b,c,d (the plane ax + by + cz = d).
dcquad::SymmetryOptions parse_symmetry(const std::string& text) {
  dcquad::SymmetryOptions symmetry;
  if (text == "none") return symmetry;
  if (text == "auto") {
    symmetry.mode = dcquad::SymmetryMode::kAuto;
    return symmetry;
  }
  double c[4];
  std::size_t pos = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t end = k < 3 ? text.find(',', pos) : text.size();
    if (end == std::string::npos) break;
    try {
      std::size_t used = 0;
      const std::string field = text.substr(pos, end - pos);
      c[k] = std::stod(field, &used);
      if (used != field.size()) break;
    } catch (const std::exception&) {
      break;
    }
    pos = end + 1;
    if (k == 3) {
      symmetry.mode = dcquad::SymmetryMode::kPlane;
      symmetry.plane = dcquad::mirror_plane_from_coefficients(c[0], c[1], c[2], c[3]);
      return symmetry;
    }
  }
  throw dcquad::Error(dcquad::ErrorKind::kInvalidInput,
                      "--symmetry: expected none, auto or four numbers a,b,c,d (the plane ax + by + cz = d), got '" +
                          text + "'");
}

// The relative densities of --density FILE: whitespace-separated positive numbers.
std::vector<double> read_density(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw dcquad::Error(dcquad::ErrorKind::kIo, "cannot open density file " + path);
  std::vector<double> density;
  std::string word;
  while (in >> word) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(value) || !(value > 0))
      throw dcquad::Error(dcquad::ErrorKind::kInvalidInput, "density file " + path + ": entry " +
                                                                std::to_string(density.size() + 1) + " ('" + word +
                                                                "') is not a positive number");
    density.push_back(value);
  }
  return density;
}

int run_cli(int argc, char** argv) {
  CLI::App app{"dcquad: divide-and-conquer quad remeshing"};
  app.set_version_flag("--version", std::string("dcquad ") + DCQUAD_VERSION);
  app.require_subcommand(1);

  dcquad::RemeshOptions options;
  std::string in, out, metrics_path;
  std::optional<std::string> report_path, ref_path, html_path;
  std::string view_html;
  std::optional<std::size_t> target_quads;
  std::optional<unsigned> threads;
  bool quiet = false, json = false;

  auto* remesh = app.add_subcommand("remesh", "remesh a triangle mesh into an all-quad mesh");
  remesh->add_option("input", in, "input triangle mesh (.obj .off .ply .stl)")->required();
  remesh->add_option("output", out, "output quad mesh (.obj .off .ply .msh)")->required();
  remesh->add_option("--target-quads", target_quads, "wanted number of output quads (default: from input size)")
      ->check(CLI::PositiveNumber);
  remesh->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::PositiveNumber);
  remesh->add_option("--seed", options.seed, "seed of every random choice")->capture_default_str();
  remesh->add_option("--feature-angle", options.feature_angle_deg, "dihedral angle of sharp edges, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  remesh->add_option("--smooth-iterations", options.smooth.iterations, "smoothing sweeps after merging (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  const std::map<std::string, dcquad::Placement> placements{{"linf", dcquad::Placement::kLinfFrontal},
                                                            {"isotropic", dcquad::Placement::kIsotropic}};
  remesh->add_option("--placement", options.quad.placement,
                     "coarse points of the blossom path: linf (frontal L-infinity) or isotropic (default)")
      ->transform(CLI::CheckedTransformer(placements, CLI::ignore_case))
      ->option_text("linf|isotropic");
  remesh->add_option("--linf-k", options.quad.linf_k, "L-infinity exclusion box of --placement linf, x the coarse size")
      ->check(CLI::Range(0.3, 1.0))
      ->capture_default_str();
  remesh->add_flag("--quad-dominant", options.quad.quad_dominant,
                   "skip the full-quad split: the recombined coarse mesh, quads and the unpaired triangles "
                   "(every submesh on the blossom path: templates, repeats and the result cache off)");
  const std::map<std::string, dcquad::TemplateMode> template_modes{{"on", dcquad::TemplateMode::kOn},
                                                                   {"off", dcquad::TemplateMode::kOff}};
  remesh->add_option("--templates", options.templates,
                     "matched submeshes (rectangles, discs) as subdivided quad templates: on (default) or off")
      ->transform(CLI::CheckedTransformer(template_modes, CLI::ignore_case))
      ->option_text("on|off");
  const std::map<std::string, dcquad::UnmatchedMethod> unmatched_methods{{"blossom", dcquad::UnmatchedMethod::kBlossom},
                                                                         {"wave", dcquad::UnmatchedMethod::kWave}};
  remesh->add_option("--unmatched", options.quad.unmatched,
                     "method for unmatched submeshes: blossom (default) or wave (singularity-free charts only for now; "
                     "a refused submesh falls back to blossom and the report says why)")
      ->transform(CLI::CheckedTransformer(unmatched_methods, CLI::ignore_case))
      ->option_text("blossom|wave");
  const std::map<std::string, dcquad::SizeFieldMode> size_modes{{"uniform", dcquad::SizeFieldMode::kUniform},
                                                                {"curvature", dcquad::SizeFieldMode::kCurvature},
                                                                {"density", dcquad::SizeFieldMode::kDensity}};
  remesh->add_option("--size-field", options.size.mode,
                     "quad size: uniform (default), curvature (h = 2 pi R / Np, Remacle) or density (--density FILE)")
      ->transform(CLI::CheckedTransformer(size_modes, CLI::ignore_case))
      ->option_text("uniform|curvature|density");
  remesh->add_option("--points-per-circle", options.size.points_per_circle,
                     "Np of --size-field curvature: quad edges per osculating circle")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  remesh->add_option("--size-ratio", options.size.max_ratio,
                     "adaptive sizes stay within [h / R, h R] of the uniform size h")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  std::optional<std::string> density_path;
  remesh->add_option("--density", density_path,
                     "relative quad density per input vertex (text: one positive number per vertex) for "
                     "--size-field density")
      ->check(CLI::ExistingFile);
  remesh->add_flag("--anisotropic", options.anisotropic,
                   "anisotropic quad sizes (mu, eta) by curl minimisation of the cross field (Zhang et al. 2010)");
  std::string symmetry_text = "none";
  remesh->add_option("--symmetry", symmetry_text,
                     "mirror-symmetric output: none (default), auto (a principal plane, if the input is symmetric "
                     "about it) or a,b,c,d (the plane ax + by + cz = d): the positive half is remeshed and mirrored")
      ->option_text("none|auto|A,B,C,D");
  remesh->add_option("--report", report_path, "write the job report (JSON) here");
  remesh->add_option("--html", html_path, "write the self-contained HTML report here");
  remesh->add_flag("--quiet", quiet, "only warnings and errors on stderr");
  CacheFlags cache_flags;
  remesh->add_option("--reuse", cache_flags.reuse_report,
                     "report (JSON) of a previous run: unchanged submeshes are reused from the result cache");
  auto* cache_dir_option = remesh->add_option(
      "--cache-dir", cache_flags.cache_dir, "result cache directory (default: $XDG_CACHE_HOME/dcquad or ~/.cache/dcquad)");
  remesh->add_flag("--no-cache", cache_flags.no_cache, "do not read or write the result cache")->excludes(cache_dir_option);
  remesh->add_option("--cache-size-mb", cache_flags.cache_size_mb, "the result cache's size bound, MiB")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  auto* metrics = app.add_subcommand("metrics", "print quality metrics of a mesh");
  metrics->add_option("mesh", metrics_path, "mesh file")->required();
  metrics->add_option("--ref", ref_path, "reference surface for Hausdorff distances");
  metrics->add_flag("--json", json, "print JSON (the names of the job report's quality)");

  auto* view = app.add_subcommand("view", "write the self-contained HTML report of any quad mesh");
  view->add_option("mesh", metrics_path, "all-quad mesh file")->required();
  view->add_option("--ref", ref_path, "input surface to show beside it");
  view->add_option("--report", report_path, "job report (JSON) of `remesh --report`");
  view->add_option("--html", view_html, "the HTML file to write")->required();
  const dcquad::client::SegmentCommand segment_command(app);
  const dcquad::client::HexmeshCommand hexmesh_command(app);  // issue 11
#ifdef DCQUAD_REMOTE
  dcquad::remote::RemoteCommands remote_commands(app, *remesh);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    if (*remesh && density_path) options.size.density = read_density(*density_path);
    if (*remesh) options.symmetry = parse_symmetry(symmetry_text);
#ifdef DCQUAD_REMOTE
    if (*remesh && remesh->get_option("--server")->count() > 0 &&
        options.size.mode == dcquad::SizeFieldMode::kDensity) {
      std::cerr << "dcquad: --size-field density needs a per-vertex density, which the service's job spec does "
                   "not carry; run it locally\n";
      return 1;
    }
    if (*remesh && remesh->get_option("--server")->count() > 0 &&
        (cache_flags.cache_dir || cache_flags.no_cache || remesh->get_option("--cache-size-mb")->count() > 0)) {
      std::cerr << "dcquad: --cache-dir, --no-cache and --cache-size-mb are local; the server keeps its own "
                   "result cache (dcquad-server --cache-dir, --cache-size-mb)\n";
      return 1;
    }
    options.target_quads = target_quads;
    options.threads = threads;
    if (const auto code = remote_commands.run(in, out, options, report_path, quiet, cache_flags.reuse_report))
      return *code;
#endif
    if (*remesh) {
      options.target_quads = target_quads;
      options.threads = threads;
      apply_cache_flags(cache_flags, options);
      return run_remesh(in, out, options, report_path, html_path, quiet);
    }
    if (*view) return run_view(metrics_path, ref_path, report_path, view_html);
    if (segment_command.selected()) return segment_command.run();
    if (hexmesh_command.selected()) return hexmesh_command.run();
    return run_metrics(metrics_path, ref_path, json);
  } catch (const dcquad::Error& e) {
    std::cerr << "dcquad: error (" << dcquad::error_kind_name(e.kind()) << "): " << e.what() << '\n';
    return exit_code(e.kind());
  } catch (const std::exception& e) {
    std::cerr << "dcquad: internal error: " << e.what() << '\n';
    return 5;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {  // anything the set-up itself throws
    std::cerr << "dcquad: internal error: " << e.what() << '\n';
    return 5;
  }
}
