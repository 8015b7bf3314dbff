// The input clean-up's first step (format 0.9 on): faces whose orientation disagrees with a neighbour's
// are turned round, so that Draco's clean-up (mesh/draco_cleanup.h) does not cut the surface along every
// such edge. Draco pairs two faces across an edge only where they run it in opposite directions; a mesh
// whose faces are oriented at random (a triangle soup, an STL export, blobby_shuffled of the corpus)
// becomes, in Draco's corner table, a mesh of tiny patches with every vertex split, which no hierarchy
// can coarsen and which Draco's own edgebreaker codes at several times the bytes of the oriented mesh.
// The faces turned round are recorded (codec/reversed_faces.h) and turned back by the decoder, so that
// the decoded triangles are the input's, orientation included.
#ifndef DRACO_IWAVELET_MESH_FACE_ORIENTATION_H_
#define DRACO_IWAVELET_MESH_FACE_ORIENTATION_H_

#include <cstdint>
#include <vector>

#include "draco_iwavelet/mesh/corner_table.h"

namespace draco_iwavelet {

// Which faces to turn round (reversed[f] = 1: face f's corners 1 and 2 exchanged) so that any two faces
// sharing an edge that no other face has, and not repeating a vertex, run it in opposite directions,
// wherever the surface is orientable: the faces are visited across such edges from the lowest face of
// each connected patch, and a patch takes whichever of its two orientations turns fewer faces round (its
// lowest face's on a tie). A consistently oriented mesh turns none. Where a patch cannot be oriented (a
// Moebius strip), the edges closing the loop keep their disagreement, as Draco would have it. Vertices
// are indices below num_vertices (faces with an index at or above it are left as they are, unpaired).
// Flat arrays, O(faces + vertices), no allocation per face. Returns the number of faces turned round.
uint32_t OrientFaces(uint32_t num_vertices, const std::vector<Face> &faces, std::vector<uint8_t> *reversed);

// Face t with its corners 1 and 2 exchanged (its orientation turned round, corner 0 kept).
inline Face Reversed(const Face &t) { return {t[0], t[2], t[1]}; }

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_FACE_ORIENTATION_H_
