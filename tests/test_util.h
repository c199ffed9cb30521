#pragma once
// Small procedural shapes and helpers shared by the tests.

#include <chrono>
#include <filesystem>
#include <string>

#include "core/mesh/indexed_mesh.h"
#include "core/quad/submesh_task.h"

// Which sanitizer instruments this test binary: GCC defines __SANITIZE_THREAD__ /
// __SANITIZE_ADDRESS__, clang answers __has_feature(thread_sanitizer / address_sanitizer).
#if defined(__has_feature)
#define DCQUAD_TEST_HAS_FEATURE(x) __has_feature(x)
#else
#define DCQUAD_TEST_HAS_FEATURE(x) 0
#endif

namespace dcquad::testing {

// Path of a real mesh of ../shared/data/meshes (or data/ when ../shared is absent).
std::string mesh_path(const std::string& file_name);
// True if that file exists (tests of optional shared meshes skip with a message otherwise).
bool mesh_exists(const std::string& file_name);

// An nx-by-ny grid of unit squares in the z=0 plane, as quads (or as 2 triangles each).
IndexedMesh make_grid(int nx, int ny, bool triangles = false);
// The axis-aligned cube [0,1]^3, each face an n-by-n grid, outward oriented, welded.
IndexedMesh make_cube(int n, bool triangles = false);
// An icosphere of the given subdivision level (level 0 = icosahedron), radius 1, triangles.
IndexedMesh make_icosphere(int level);
// An open cylinder (no caps) of radius 1, height h: nu segments around, nv along, triangles.
IndexedMesh make_open_cylinder(int nu, int nv, double height);
// A plate [0,n]x[0,1]x[0,1] with n round holes of radius 0.25 (16 segments) through it, one per
// unit cell; the hole walls have `layers` rows of triangles. Closed, welded, outward oriented.
IndexedMesh make_plate_with_holes(int n, int layers);
// The length of the bounding-box diagonal of a mesh with at least one point.
double bbox_diagonal(const IndexedMesh& mesh);

// The worst scaled Jacobian over a submesh result's quads (1 with none).
double min_scaled_jacobian(const SubmeshQuads& quads);

// The whole content of a file ("" if it cannot be read).
std::string read_bytes(const std::filesystem::path& path);
// A new, empty directory under the system's temporary directory, named prefix-tag-<random>.
std::filesystem::path make_temp_dir(const std::string& prefix, const std::string& tag);

// ---- time budgets under sanitizers ----------------------------------------------------------
// How many times slower this binary runs than a plain build: ThreadSanitizer 10 (its documented
// slowdown is 5-15x), AddressSanitizer 3 (~2x documented), otherwise 1. Every time budget a test
// sets for itself (call deadlines, bounded waits for a server, a stage or a port, "promptly" upper
// bounds) goes through scaled_time(), so a sanitizer build fails on a report, never on the clock. A budget the
// test must see EXCEEDED (a job timeout, a short call deadline) is NOT scaled: a slower build only
// exceeds it sooner, so the test still proves the same thing.
#if defined(__SANITIZE_THREAD__) || DCQUAD_TEST_HAS_FEATURE(thread_sanitizer)
inline constexpr int kSanitizerSlowdown = 10;
#elif defined(__SANITIZE_ADDRESS__) || DCQUAD_TEST_HAS_FEATURE(address_sanitizer)
inline constexpr int kSanitizerSlowdown = 3;
#else
inline constexpr int kSanitizerSlowdown = 1;
#endif

// `budget` times kSanitizerSlowdown, in the same duration type.
template <class Rep, class Period>
constexpr std::chrono::duration<Rep, Period> scaled_time(std::chrono::duration<Rep, Period> budget) {
  return budget * kSanitizerSlowdown;
}
// The same for a budget in seconds.
constexpr double scaled_seconds(double seconds) { return seconds * kSanitizerSlowdown; }

}  // namespace dcquad::testing
