// The input checks that run before Draco's code sees a mesh or a file: what the encoder and the tools refuse,
// with a message that names what is wrong and where, where Draco 1.5.5 would crash, hang or allocate
// without bound (draco_encoder does too). Draco trusts its input; found here (input_check.cc has the
// details):
//
//  - A face index >= the number of points (-1 read as 4294967295, or 2,000,000,000 in a PLY of 4 vertices).
//    Draco's reader stores it as it is, and its corner table (CornerTable::ComputeOppositeCorners, in the
//    clean-up's edgebreaker round trip) grows an array to the index + 1: the index 2^32 - 1 wraps that size
//    to 0 and the write after it segfaults; 2e9 allocates 8 GB at a time until bad_alloc. When the file
//    repeats a vertex, Draco's reader itself reads out of bounds (Mesh::ApplyPointIdDeduplication, and for
//    OBJ PointAttribute::DeduplicateValues) and segfaults.
//  - Finite coordinates whose range (max - min, in float) overflows: Draco's quantization
//    (AttributeQuantizationTransform) takes the infinite range, quantizes to INT_MIN (NaN cast to int), and
//    its entropy coder (ComputeShannonEntropy) indexes a histogram with the wrapped symbol and segfaults.
//  - Positions that are not 32-bit floats (an int32 PLY): the quantization (ComputeParameters) reads their
//    bytes as floats, so such a mesh was coded as garbage (all zeros), or with an infinite range as above.
//  - A directory (or a FIFO, a device) as the input: Draco's StdioFileReader opens it, takes the
//    directory's seek offset as its size and allocates it (bad_alloc); std::ifstream throws
//    std::ios_base::failure reading it; a FIFO blocks.
//  - In the readers: a PLY element count beyond what the file holds (PlyElement reserves count * size bytes
//    while parsing the header: std::length_error), binary PLY data shorter than its header says (read past
//    the buffer), a vertex property read as a scalar that is a list, an STL shorter than its triangle count
//    (the count is allocated first), OBJ lines that Draco's two passes over the file count differently (a
//    face line with text after its indices, "usemtl" without a name, a lone carriage return: corners
//    without a vertex, or values written past the attribute), an OBJ "mtllib" that names a directory.
//
// glTF and Draco files are not pre-scanned (tinygltf and Draco's decoder check their own input); every
// mesh read goes through CheckMeshForEncoding.
#ifndef DRACO_IWAVELET_MESH_INPUT_CHECK_H_
#define DRACO_IWAVELET_MESH_INPUT_CHECK_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "draco/core/status.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"

namespace draco_iwavelet {

// Draco counts corners, points and values in int32 (CornerTable, the edgebreaker coder, the PLY and OBJ
// readers): at most this many points and position values, and a third of it faces.
constexpr uint32_t kMaxInputPoints = 0x7fffffff;
constexpr uint32_t kMaxInputFaces = kMaxInputPoints / 3;

// OK when `mesh` can go to Encode() (and to Draco's encoder): at least one face and at most kMaxInputFaces,
// at most kMaxInputPoints points; a position attribute of at least 3 FLOAT32 components, packed, whose
// buffer holds its values (at most kMaxInputPoints); every face corner a point index < num_points() whose
// position value index is < the attribute's size; every position value finite, and on every component a
// range (max - min over all values, in float, as Draco's quantization computes it) that is finite.
// Otherwise the first problem, e.g. "face 1 corner 2 has point index 4294967295 (-1 as a signed int), but
// the mesh has 4 points", "position 2 is not a finite number (y = nan)", "the x range of the positions,
// -3.00000001e+38 to 3.00000001e+38, overflows a float". Points no face uses are not looked at (Draco's
// OBJ reader leaves some without a position). Linear time, no allocation but the message.
draco::Status CheckMeshForEncoding(const draco::Mesh &mesh);

// OK when `path` is a regular file this process can open for reading. Otherwise IO_ERROR, each its own
// message naming the path: "'PATH' does not exist", "'PATH' is a directory, not a file", "'PATH' is not a
// regular file (a FIFO, a socket or a device)", "cannot read 'PATH': Permission denied" (or whatever the
// system says). The file can still change before it is read.
draco::Status CheckRegularFile(const std::string &path);

// The whole of `path`, a regular file (CheckRegularFile), into *bytes; the messages of a failure start with
// the path in quotes. Allocates the file's size once.
draco::Status ReadRegularFile(const std::string &path, std::vector<uint8_t> *bytes);

// Draco's reader for the file's extension (LowercaseFileExtension), checked before it runs: for PLY
// (ASCII and binary little endian), OBJ and STL, a scan of the file with Draco's own parsing rules, in
// memory the size of the file (freed before Draco's reader runs, so the peak is Draco's), that refuses
// what would crash or overrun Draco's reader or leave a mesh CheckMeshForEncoding refuses anyway: a face
// index outside the vertices ("face 1 of the PLY has vertex index -1 at corner 2, but the file has 4
// vertices"; "line 6: the face refers to position 9, but the file has 4"), counts beyond what the file
// holds or beyond Draco's int32 counters, and the reader's other traps listed at the top of this file.
// Other extensions: OK. The file must be a regular file (CheckRegularFile). Messages do not name the path.
draco::Status PrescanMeshFile(const std::string &path);

// The mesh in `path` as draco::ReadMeshFromFile reads it (the encoder's input), read only when it is safe:
// CheckRegularFile, PrescanMeshFile, Draco's reader (an exception it throws, e.g. bad_alloc on a file
// larger than memory, becomes an error), then CheckMeshForEncoding. Every error message starts with the
// path in quotes.
draco::StatusOr<std::unique_ptr<draco::Mesh>> ReadMeshForEncoding(const std::string &path);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_MESH_INPUT_CHECK_H_
