// Generated meshes with attributes (texture coordinates, normals, colours, tangents, joints, weights, generic)
// and known seams, for the attribute coder's tests: built per corner with draco::TriangleSoupMeshBuilder
// and deduplicated as Draco's readers leave a mesh (attribute values, then points), so a point is split
// exactly where an attribute has a seam. Geometry from generators.h; every value is a deterministic
// function of the geometry (no randomness).
#ifndef DRACO_IWAVELET_TESTDATA_ATTRIBUTE_MESHES_H_
#define DRACO_IWAVELET_TESTDATA_ATTRIBUTE_MESHES_H_

#include <memory>
#include <vector>

#include "draco/mesh/mesh.h"

namespace draco_iwavelet {
namespace testdata {

// The sphere of these meshes: SubdivideUniformly(Icosahedron(), 3, true), 1280 faces, 642 positions. Its
// poles (for spherical coordinates) are two opposite vertices of the icosahedron.

// Float TEX_COORD from spherical coordinates: a seam along one meridian (faces that straddle it have
// u + 1 on their corners on the u ~ 0 side) and at both poles (the pole vertex takes, in each of its five
// faces, the mean u of that face's other two corners: five values on one position).
std::unique_ptr<draco::Mesh> SphereWithUvSeam();
// Float NORMAL per face (the face's geometric normal on all three corners): every edge is a crease, each
// position carries as many normals as faces around it.
std::unique_ptr<draco::Mesh> SphereWithFlatNormals();
// Float NORMAL per vertex (the normalized position): no crease, one normal per position.
std::unique_ptr<draco::Mesh> SphereWithSmoothNormals();
// Two float TEX_COORD attributes: the first with the seams of SphereWithUvSeam, the second a planar
// projection along the pole axis, per vertex (no seam).
std::unique_ptr<draco::Mesh> SphereWithTwoUvSets();

// Blob(24) (irregular, marching tetrahedra) with float RGB COLOR per vertex, from two different colour
// functions on the two sides of the plane x = 0 (a face's side by its centroid): a colour border along
// the loop of vertices where the two regions meet, each of them with two colours.
std::unique_ptr<draco::Mesh> BlobWithColorBorder();
// Torus(48, 16) with normalized uint8 RGBA COLOR per vertex, alpha varying too, and a band of faces
// (a quarter of the way round) in colours of its own: colour borders along two meridian loops.
std::unique_ptr<draco::Mesh> TorusWithRgba8Colors();

// Torus(48, 16) as a skinned mesh: float TEX_COORD from the grid (u = i / 48, v = j / 16, seams along the
// two loops where the grid wraps, both at the one corner where they cross), float NORMAL per vertex (the
// torus's exact normals, no crease), float TANGENT with 4 components per vertex (w = +1 on one half, -1 on
// the other, no seam), uint16 JOINTS with 4 components and float WEIGHTS with 4 components per vertex (no
// seams).
std::unique_ptr<draco::Mesh> SkinnedTorus();
// Torus(48, 16) with three GENERIC attributes, in this order: uint16 x 4 (joint-like indices, per vertex),
// float x 4 (weight-like, per vertex) and uint8 x 1 (a band id, per face: integer seams along the 8 loops
// between bands).
std::unique_ptr<draco::Mesh> TorusWithGenericAttributes();

// A cube (8 corners, 12 triangles) 1:4 subdivided three times (768 faces, flat): float TEX_COORD with
// every face of the cube its own island in a 3 x 2 atlas (seams along all 12 cube edges: every vertex on
// an edge of the cube carries two UVs, the 8 cube corners three), and float NORMAL per cube face (creases
// on the same edges).
std::unique_ptr<draco::Mesh> CubeWithUvIslands();

// Grid(32) (2048 faces, open) over a bumpy height field: float TEX_COORD = (x, y) of the flat grid, float
// NORMAL and float TANGENT x 4 per vertex as MikkTSpace makes them from the faces (the sum of the faces'
// normals; of the faces' directions of growing u, made orthogonal to the normal; w = +1). No seams.
std::unique_ptr<draco::Mesh> BumpyGridWithTangents();

// All of the above by name (names usable in test names: letters, digits, underscores).
struct AttributeMeshGenerator {
  const char *name;
  std::unique_ptr<draco::Mesh> (*make)();
};
const std::vector<AttributeMeshGenerator> &AttributeMeshGenerators();

}  // namespace testdata
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TESTDATA_ATTRIBUTE_MESHES_H_
