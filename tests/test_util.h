#pragma once
// Small procedural shapes and helpers shared by the tests.

#include <string>

#include "core/mesh/indexed_mesh.h"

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

}  // namespace dcquad::testing
