// Generated test meshes with known structure: exact counts for tests, no files to commit.
#ifndef DRACO_IWAVELET_TESTDATA_GENERATORS_H_
#define DRACO_IWAVELET_TESTDATA_GENERATORS_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {
namespace testdata {

// The regular icosahedron: 12 vertices of valence 5, 20 faces, on the unit sphere.
IndexedMesh Icosahedron();

// `times` rounds of 1:4 subdivision (every edge split at its midpoint, projected on the unit sphere when
// `to_sphere`), by the project's own forward subdivision: 20 * 4^times faces from the icosahedron.
IndexedMesh SubdivideUniformly(const IndexedMesh &mesh, int times, bool to_sphere);

// A torus as a regular grid of nu x nv quads, each cut along the same diagonal: every vertex valence 6.
IndexedMesh Torus(int nu, int nv, float major_radius, float minor_radius);

// Marching tetrahedra (the cube grid cut into 6 tetrahedra along its main diagonal, Kuhn's
// triangulation) on the zero set of `field` over the cube [-extent, extent]^3 with `cells` cells per
// axis; faces oriented with the field increasing outwards. Irregular connectivity, as marching cubes.
IndexedMesh MarchingTetrahedra(const std::function<float(float, float, float)> &field, float extent, int cells);

// Random consistent subdivision codes for `coarse`: each interior edge split with probability
// `split_probability`, each 3:1 face's diagonal at random, from a deterministic generator seeded by
// `seed`. Subdividing by them gives an irregular mesh whose inverse is known.
std::vector<uint8_t> RandomSubdivisionCodes(const CornerTable &coarse, double split_probability, uint32_t seed);
// The same, boundary edges split too, each with probability `boundary_split_probability` (drawn after the
// interior edges, so that 0 gives exactly the codes above).
std::vector<uint8_t> RandomSubdivisionCodes(const CornerTable &coarse, double split_probability,
                                            double boundary_split_probability, uint32_t seed);

// `times` rounds of random irregular subdivision (RandomSubdivisionCodes with the two probabilities and
// seeds seed, seed + 1, ...), new vertices at edge midpoints: an irregular mesh with boundary splits.
IndexedMesh SubdivideRandomly(const IndexedMesh &mesh, int times, double split_probability,
                              double boundary_split_probability, uint32_t seed);

// Open surfaces with known structure. The icosahedron without its face 0 (a hole of 3 edges), 1:4
// subdivided `times` times onto the unit sphere: 19 * 4^times faces, one boundary loop of 3 * 2^times
// edges.
IndexedMesh IcosphereWithHole(int times);
// A flat n x n grid of quads over [0, 1]^2, each cut along the same diagonal: 2 n^2 faces, one boundary
// loop of 4 n edges.
IndexedMesh Grid(int n);
// Two apexes joined to a ring of n vertices in the plane z = 0: 2 n faces, closed, the apexes of valence n
// (the hubs that make fan walks and per-vertex buckets quadratic).
IndexedMesh DoubleCone(int n);

// A genus-0 metaball blob (three merged balls), irregular.
IndexedMesh Blob(int cells);
// A gyroid sheet clipped by a ball (the solid where sin x cos y + sin y cos z + sin z cos x < 0, inside
// radius 0.9 of [-1, 1]^3 at `periods` periods across): closed, very high genus, many components; about
// 33 * cells^2 faces at 2 periods. The large-mesh test and benchmark make their 2M-face mesh with it.
IndexedMesh GyroidBall(int cells, float periods);
// The cells of the 2M-face gyroid ball at 2 periods.
constexpr int kGyroid2mCells = 250;  // 2,058,060 faces, 1,028,946 vertices
// A closed surface of the given genus (a row of `genus` merged tori), irregular.
IndexedMesh GenusSurface(int genus, int cells);

}  // namespace testdata
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TESTDATA_GENERATORS_H_
