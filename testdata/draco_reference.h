// The independent reference of the lossless tests: Draco's own edgebreaker round trip.
#ifndef DRACO_IWAVELET_TESTDATA_DRACO_REFERENCE_H_
#define DRACO_IWAVELET_TESTDATA_DRACO_REFERENCE_H_

#include <memory>
#include <vector>

#include "draco/attributes/point_attribute.h"
#include "draco/core/status_or.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/mesh/draco_conversion.h"

namespace draco_iwavelet {
namespace testdata {

// `mesh` through draco::Encoder (edgebreaker, positions quantized with `qp` bits, the default speed) and
// draco::Decoder, as triangles over the decoded positions.
draco::StatusOr<IndexedMesh> DracoRoundTrip(const draco::Mesh &mesh, int qp);

// Quantization bits by attribute type, as draco_encoder's -qp -qt -qn -qc -qg and draco_transcoder's -qtg
// -qw: above 0 float attributes of the type are quantized at those bits, 0 they are not (Draco codes the
// floats exactly), below 0 every attribute of the type is dropped. Integer attributes are coded exactly
// whatever their type's bits (unless dropped). The defaults are the tools' defaults, positions at 12.
struct AttributeBits {
  int position = 12, tex_coord = 10, normal = 8, color = 8, generic = 8, tangent = 8, weights = 8;
};
// The types AttributeBits has bits for: POSITION, NORMAL, COLOR, TEX_COORD, GENERIC, TANGENT, WEIGHTS.
const std::vector<draco::GeometryAttribute::Type> &AttributeBitsTypes();
// The bits for `type`; 0 for the types without a setting (JOINTS, MATERIAL: integers, coded exactly).
int BitsForType(const AttributeBits &bits, draco::GeometryAttribute::Type type);

// `mesh` through draco::Encoder (edgebreaker, the default speed) and draco::Decoder, at `bits`: positions
// at bits.position, every other type with bits above 0 SetAttributeQuantization'd, types at 0 left unset,
// and the attributes of types below 0 removed from a copy of the mesh before encoding (its points then
// deduplicated). The copy's own Draco compression options (glTF) are switched off, so `bits` decides.
// Draco's bitstream writes TANGENT, MATERIAL, JOINTS and WEIGHTS as GENERIC: the decoded attributes get
// the input's types back (matched by unique id, which the bitstream keeps), as Draco's glTF transcoder
// gets them back from the glTF file.
draco::StatusOr<std::unique_ptr<draco::Mesh>> DracoRoundTripMesh(const draco::Mesh &mesh, const AttributeBits &bits);
// `decoded`, Draco's decode of `input` (or of a copy of it with attributes removed), with each attribute's
// type taken from the attribute of `input` with the same unique id, as DracoRoundTripMesh gives its result
// (Draco's bitstream writes TANGENT, MATERIAL, JOINTS and WEIGHTS as GENERIC), in a new mesh. Fails on a
// decoded attribute that matches none of the input's.
draco::StatusOr<std::unique_ptr<draco::Mesh>> WithInputAttributeTypes(const draco::Mesh &input,
                                                                      const draco::Mesh &decoded);
// The same settings on draco_iwavelet's encoder: SetAttributeQuantization for every type of
// AttributeBitsTypes() (0 and negative values too: its defaults are not 0).
void ApplyAttributeBits(Encoder *encoder, const AttributeBits &bits);

// The mesh's attributes in canonical order: by type (POSITION first), then by order among the attributes
// of that type (GetNamedAttribute(type, i)).
std::vector<const draco::PointAttribute *> CanonicalAttributes(const draco::Mesh &mesh);
// One value's components as doubles, exactly as stored (integers as the integers, not normalized).
std::vector<double> AttributeValue(const draco::PointAttribute &attribute, draco::AttributeValueIndex index);
// The attribute's value at every corner of every face, faces with a repeated position (two corners on the
// same position value index, which Draco's encoder drops) left out: a sorted multiset.
std::vector<std::vector<double>> AttributeCornerValues(const draco::Mesh &mesh, const draco::PointAttribute &attribute);
// Every corner's tuple, sorted: the position's x, y, z, then each attribute's components in canonical order
// (CanonicalAttributes), as doubles; faces with a repeated position left out (faces whose positions are
// distinct values that quantization made equal are kept, as Draco keeps them). Two meshes with equal tuples
// hold the same corners with the same values, whatever their numbering of points, values and faces.
std::vector<std::vector<double>> CornerTuples(const draco::Mesh &mesh);
// The same without the position (the attributes' components only).
std::vector<std::vector<double>> CornerAttributeTuples(const draco::Mesh &mesh);

}  // namespace testdata
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TESTDATA_DRACO_REFERENCE_H_
