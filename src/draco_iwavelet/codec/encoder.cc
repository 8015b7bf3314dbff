#include "draco_iwavelet/codec/encoder.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

#include "draco/core/encoder_buffer.h"
#include "draco_iwavelet/bitstream/byte_io.h"
#include "draco_iwavelet/bitstream/checksum.h"
#include "draco_iwavelet/bitstream/header.h"
#include "draco_iwavelet/codec/attribute_encoder.h"
#include "draco_iwavelet/codec/base_encoder.h"
#include "draco_iwavelet/codec/coarse_level_search.h"
#include "draco_iwavelet/codec/codec_shared.h"
#include "draco_iwavelet/codec/level_stages.h"
#include "draco_iwavelet/codec/rebuild_progress.h"
#include "draco_iwavelet/codec/reversed_faces.h"
#include "draco_iwavelet/codec/run_alongside.h"
#include "draco_iwavelet/mesh/draco_cleanup.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "draco_iwavelet/wavelet/lifting.h"
#include "draco_iwavelet/wavelet/quantization.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The levels in the decoder's numbering, from the base the decoder will see. records[j] takes level j
// to level j + 1; the rebuild makes them coarse to fine, and without the update step each level can be
// coded as soon as it and the next exist: the two predictors' codings then follow the rebuild on their
// own threads. With the update step the geometry is analysed finest first (the update changes the
// coarse values each coarser level starts from), after the whole rebuild.
struct LevelRecord {
  CornerTable coarse;
  std::vector<uint8_t> coarse_codes;
  std::vector<std::array<VertexIndex, 2>> parents;
  std::vector<std::vector<CornerIndex>> swap_corners;
  // The coarse level's values (the input's, in this numbering).
  std::vector<IntPosition> coarse_values;
  // From the rebuild's subdivision: the corner of each new vertex's coarse edge, the new vertex of each
  // coarse corner's edge.
  std::vector<CornerIndex> parent_corners;
  std::vector<VertexIndex> edge_vertex;
  // Made by the first coding to need them (the same for either predictor): without the update step the
  // split and diagonal flags as coded (a coded section is never empty).
  std::once_flag prepared;
  draco::Status prepare_status;
  std::vector<uint8_t> codes;
  CodeModels code_models;  // the split and diagonal models after these codes (carried to the next level)
};

// The chunks of every level coded with one predictor: chunks[j][i] is stage i's of record j (the
// attribute stages' are added once the predictor is chosen).
struct CodedLevels {
  std::vector<std::vector<std::vector<uint8_t>>> chunks;
  // With the update step: lifted[j], level j's positions as the decoder has them (the attributes are
  // predicted from them).
  std::vector<std::vector<IntPosition>> lifted;
  size_t bytes() const {
    size_t n = 0;
    for (const auto &level : chunks) {
      for (const auto &chunk : level) n += chunk.size();
    }
    return n;
  }
  size_t stage_bytes(size_t stage) const {
    size_t n = 0;
    for (const auto &level : chunks) n += stage < level.size() ? level[stage].size() : 0;
    return n;
  }
};

// The stream from its parts: header, base (and its checksum), the levels coded with `predictor`; stats,
// when given, gets everything but the clean-up.
std::vector<uint8_t> AssembleStream(const Hierarchy &h, const CornerTable &table, const QuantizationParams &params,
                                    const FormatFeatures &features, const EncoderOptions &options, Predictor predictor,
                                    const std::vector<uint8_t> &base_bytes, const std::vector<uint8_t> &base_low_bytes,
                                    const std::vector<AttributeDescriptor> &attributes,
                                    const std::vector<uint8_t> &base_attribute_bytes,
                                    const std::vector<size_t> &attribute_bytes, const CodedLevels &coded,
                                    const std::vector<uint8_t> *reversed_bytes, int base_compression_level,
                                    uint32_t base_vertices, EncoderStats *stats) {
  // Vertices without faces are not coded (Draco drops them too).
  uint32_t referenced = 0;
  for (uint32_t v = 0; v < table.num_vertices(); ++v) referenced += !table.IsIsolated(VertexIndex(v));
  StreamHeader header;
  header.version_minor = static_cast<uint8_t>(options.format_minor);
  header.quantization_bits = static_cast<uint8_t>(params.bits);
  header.predictor = static_cast<uint8_t>(predictor);
  header.lifting = options.lifting;
  header.weighted_update = options.lifting && options.weighted_update;
  header.flags = features.level_frames && options.checksums ? kFlagChecksums : 0;
  // The reversed faces' chunk: the finest level's last (in coded.chunks already), or the base's.
  if (reversed_bytes != nullptr) header.flags |= kFlagReversedFaces;
  header.origin = params.origin;
  header.range = params.range;
  header.num_vertices = referenced;
  header.num_faces = table.num_faces();
  header.num_levels = h.levels.size();
  header.attributes = attributes;
  ByteWriter out;
  WriteHeader(header, &out);
  const size_t header_bytes = out.data().size();
  out.PutChunk(base_bytes);
  if (BaseLowBits(params.bits) > 0) out.PutChunk(base_low_bytes);
  if (!attributes.empty()) out.PutChunk(base_attribute_bytes);
  if (reversed_bytes != nullptr && h.levels.empty()) out.PutChunk(*reversed_bytes);
  if (header.checksums()) out.PutU32(Crc32(out.data().data(), out.data().size()));
  std::vector<size_t> prefix_bytes = {out.data().size()};
  for (const auto &level : coded.chunks) {
    if (features.level_frames) {
      // One frame holding the stages' chunks, then its checksum (bitstream/layout.h).
      ByteWriter frame;
      for (const auto &chunk : level) frame.PutChunk(chunk);
      const size_t begin = out.data().size();
      out.PutChunk(frame.data());
      if (header.checksums()) out.PutU32(Crc32(out.data().data() + begin, out.data().size() - begin));
    } else {
      for (const auto &chunk : level) out.PutChunk(chunk);
    }
    prefix_bytes.push_back(out.data().size());
  }
  const size_t connectivity_bytes = coded.stage_bytes(0), geometry_bytes = coded.stage_bytes(1);

  if (stats != nullptr) {
    stats->vertices = referenced;
    stats->faces = table.num_faces();
    stats->levels = static_cast<uint32_t>(h.levels.size());
    stats->base_faces = static_cast<uint32_t>(h.base_faces.size());
    stats->base_vertices = base_vertices;
    stats->header_bytes = header_bytes;
    stats->base_bytes = base_bytes.size() + base_low_bytes.size();
    stats->connectivity_bytes = connectivity_bytes;
    stats->geometry_bytes = geometry_bytes;
    stats->reversed_faces_bytes = reversed_bytes != nullptr ? reversed_bytes->size() : 0;
    stats->total_bytes = out.data().size();
    stats->prefix_bytes = std::move(prefix_bytes);
    stats->attributes = attributes;
    stats->attribute_bytes = attribute_bytes;
    stats->predictor = predictor;
    stats->base_compression_level = base_compression_level;
  }
  return out.data();
}

// The stream of a built hierarchy: header, base, levels. stats, when given, gets everything but the
// clean-up.
draco::StatusOr<std::vector<uint8_t>> EncodeHierarchy(
    const Hierarchy &h, const CornerTable &table, const QuantizationParams &params,
    const std::vector<IntPosition> &values, const EncoderAttributes &attributes, const std::vector<uint8_t> &reversed,
    const FormatFeatures &features, const EncoderOptions &options, EncoderStats *stats) {
  std::vector<uint8_t> base_bytes, base_low_bytes;
  RebuiltLevel base;
  int base_compression_level = 0;
  DRACO_RETURN_IF_ERROR(EncodeBase(h, values, options.compression_level, BaseLowBits(params.bits), &base_bytes,
                                   &base_low_bytes, &base, &base_compression_level));

  const size_t num_levels = h.levels.size();
  std::vector<LevelRecord> records(num_levels);
  CornerTable finest;                            // the input in this numbering
  std::vector<IntPosition> finest_values;        // and its values
  std::vector<VertexIndex> finest_input_vertex;  // and the input vertex of each of its vertices
  const uint32_t base_vertices = base.mesh.num_vertices();
  // After the rebuild's visit of level L, L + 1 items are ready: records 0 .. L - 1 are complete, and level
  // L's own mesh, values and codes are in records[L] (in `finest` for the finest level), all that a coding
  // of record L - 1 needs besides it.
  RebuildProgress progress(options.threads);
  // Each level as the rebuild visits it completes the record below it and starts its own, so that the
  // codings of record L - 1 run while the rebuild makes level L + 1 (dragon_vrip's coding stage: the
  // codings of its second finest level used to wait for the finest one to be rebuilt).
  draco::Status rebuild_status;
  auto visit_level = [&](RebuiltLevel &level) {
    const size_t l = static_cast<size_t>(level.level);
    if (l > 0) {
      LevelRecord &r = records[l - 1];
      r.parents = std::move(level.parents);
      r.parent_corners = std::move(level.parent_corners);
      r.edge_vertex = std::move(level.edge_vertex);
      r.swap_corners = std::move(level.swap_corners);
    }
    const uint32_t n = level.mesh.num_vertices();
    std::vector<IntPosition> &level_values = l == num_levels ? finest_values : records[l].coarse_values;
    level_values.resize(n);
    for (uint32_t v = 0; v < n; ++v) level_values[v] = values[level.input_vertex[v].value()];
    if (l == num_levels) {
      finest = std::move(level.mesh);
      if (!attributes.descriptors.empty() || !reversed.empty()) finest_input_vertex = std::move(level.input_vertex);
    } else {
      // A copy: the rebuild subdivides this level next, while the codings of the record below read it.
      records[l].coarse = level.mesh;
      records[l].coarse_codes = level.codes;
    }
    progress.Publish(l + 1, false);
  };
  auto rebuild = [&]() {
    try {
      rebuild_status = RebuildLevels(h, std::move(base), visit_level);
    } catch (...) {
      progress.Publish(progress.ready(), true);  // the codings stop waiting
      throw;
    }
    progress.Publish(rebuild_status.ok() ? num_levels + 1 : progress.ready(), true);
  };

  // Record j's split and diagonal flags as coded without the update step, made once by whichever coding
  // needs them first, after record j - 1's (whose models they start from: CodeModels).
  std::function<draco::Status(size_t)> prepare = [&](size_t j) -> draco::Status {
    LevelRecord &r = records[j];
    std::call_once(r.prepared, [&] {
      r.prepare_status = j > 0 ? prepare(j - 1) : draco::OkStatus();
      if (!r.prepare_status.ok()) return;
      if (j > 0) r.code_models = records[j - 1].code_models;
      draco::EncoderBuffer buffer;
      r.prepare_status =
          EncodeLevelCodes(features, r.coarse, r.coarse_codes, &r.coarse_values, &buffer, &r.code_models);
      r.codes.assign(buffer.data(), buffer.data() + buffer.size());
    });
    return r.prepare_status;
  };
  // Level j (record j) through the stages (level_stages.h), appended to *coded as one frame; decoded_values:
  // level j's values as the decoder holds them when it starts level j + 1; codes its split and diagonal
  // flags as coded, or null for the prepared ones (made when the connectivity stage asks, if no coding has
  // made them yet). With fine_values (level j + 1's values; only without the update step, where the
  // decoder predicts from the analysed values themselves) the position stage makes *details as
  // fine_values minus the predictions; else they are given.
  auto code_level = [&](size_t j, Predictor predictor, const std::vector<IntPosition> &decoded_values,
                        const std::vector<IntPosition> *fine_values, std::vector<IntPosition> *details,
                        const std::vector<uint8_t> *codes, std::vector<std::unique_ptr<LevelStageEncoder>> *stages,
                        std::vector<IntPosition> *predicted, std::vector<uint8_t> *rounding,
                        CodedLevels *coded) -> draco::Status {
    const LevelRecord &r = records[j];
    LevelState level;
    level.features = &features;
    level.predictor = predictor;
    level.lifting = options.lifting;
    level.weighted_update = options.lifting && options.weighted_update;
    level.base_vertices = base_vertices;
    level.coarse = &r.coarse;
    level.coarse_values = &decoded_values;
    level.parents = &r.parents;
    level.parent_corners = &r.parent_corners;
    level.edge_vertex = &r.edge_vertex;
    level.fine = j + 1 < num_levels ? &records[j + 1].coarse : &finest;  // the level's own mesh
    level.predicted = predicted;
    level.rounding = rounding;
    level.swap_corners = &r.swap_corners;
    level.split_codes = [&, j, codes]() -> draco::StatusOr<const std::vector<uint8_t> *> {
      if (codes != nullptr) return codes;
      DRACO_RETURN_IF_ERROR(prepare(j));
      return &records[j].codes;
    };
    level.fine_values = fine_values;
    level.details = details;
    std::vector<std::vector<uint8_t>> chunks(kLevelChunks);
    for (size_t i = 0; i < kLevelChunks; ++i) DRACO_RETURN_IF_ERROR((*stages)[i]->Encode(&level, &chunks[i]));
    coded->chunks.push_back(std::move(chunks));
    return draco::OkStatus();
  };
  // Every level with one predictor, coarse to fine, each as soon as the rebuild has it and the next.
  auto code_levels = [&](Predictor predictor, CodedLevels *coded) -> draco::Status {
    std::vector<IntPosition> details, predicted;
    std::vector<uint8_t> rounding;
    // The attribute stages run once the predictor is chosen (code_attributes).
    std::vector<std::unique_ptr<LevelStageEncoder>> stages = MakeLevelStageEncoders(features, {});
    if (stages.size() != kLevelChunks) return Error("the level stages do not match the level chunks");
    if (!options.lifting) {
      for (size_t j = 0; j < num_levels; ++j) {
        // Record j's codes need level j only: made here when the next level is still being rebuilt.
        if (!progress.WaitFor(j + 1)) return Error("the levels could not be rebuilt");
        if (!progress.Has(j + 2)) {
          const RebuildProgress::Slot slot(&progress);
          DRACO_RETURN_IF_ERROR(prepare(j));
        }
        if (!progress.WaitFor(j + 2)) return Error("the levels could not be rebuilt");
        const LevelRecord &r = records[j];
        const std::vector<IntPosition> &fine_values = j + 1 < num_levels ? records[j + 1].coarse_values : finest_values;
        const RebuildProgress::Slot slot(&progress);
        DRACO_RETURN_IF_ERROR(code_level(j, predictor, r.coarse_values, &fine_values, &details, nullptr, &stages,
                                         &predicted, &rounding, coded));
      }
      return draco::OkStatus();
    }
    if (!progress.WaitFor(num_levels + 1)) return Error("the levels could not be rebuilt");
    // lifted[j]: level j's values after the update steps of the levels above it.
    std::vector<std::vector<IntPosition>> level_details(num_levels), lifted(num_levels);
    std::vector<IntPosition> level_values = finest_values, update;
    UpdateSupports supports;
    for (size_t j = num_levels; j-- > 0;) {
      const LevelRecord &r = records[j];
      AnalyzeLevel(predictor, r.coarse, r.parents, r.parent_corners, level_values, &level_details[j]);
      level_values.resize(r.coarse.num_vertices());
      // No update of the base vertices: their values travel in the Draco stream encoded above.
      const CornerTable &fine = j + 1 < num_levels ? records[j + 1].coarse : finest;
      if (!ComputeLevelUpdate(options.weighted_update, r.coarse, &r.coarse_codes, fine, r.parents, level_details[j],
                              base_vertices, &supports, &update)) {
        return Error("the update's supports do not match the level");
      }
      if (!AddUpdate(update, &level_values)) return Error("a lifted value leaves the 32-bit range");
      lifted[j] = level_values;
    }
    CodeModels code_models;  // carried from level to level (0.9 on)
    for (size_t j = 0; j < num_levels; ++j) {
      draco::EncoderBuffer codes;
      DRACO_RETURN_IF_ERROR(
          EncodeLevelCodes(features, records[j].coarse, records[j].coarse_codes, &lifted[j], &codes, &code_models));
      const std::vector<uint8_t> lifted_codes(codes.data(), codes.data() + codes.size());
      DRACO_RETURN_IF_ERROR(code_level(j, predictor, lifted[j], nullptr, &level_details[j], &lifted_codes, &stages,
                                       &predicted, &rounding, coded));
    }
    coded->lifted = std::move(lifted);
    return draco::OkStatus();
  };
  // The butterfly predicts smooth, evenly sampled surfaces better, the midpoint flat CAD parts and uneven
  // sampling (qp 12: fandisk 15,508 -> 14,678 bytes, blade 5,642 -> 5,182, but camel 17,753 -> 19,528);
  // with choose_predictor both are coded and the smaller kept. With options.threads > 1 they are coded
  // on two threads while this one rebuilds the levels (the same bytes either way).
  Predictor predictor = options.predictor;
  const Predictor other = predictor == Predictor::kButterfly ? Predictor::kMidpoint : Predictor::kButterfly;
  const bool both = options.choose_predictor && num_levels > 0;
  CodedLevels coded, other_coded;
  draco::Status status, other_status;
  bool out_of_memory = false;
  RunAlongside(
      options.threads, rebuild, [&] { status = code_levels(predictor, &coded); },
      [&] { other_status = both ? code_levels(other, &other_coded) : draco::OkStatus(); }, &out_of_memory);
  DRACO_RETURN_IF_ERROR(rebuild_status);
  if (out_of_memory) return Error("out of memory while coding the levels");
  DRACO_RETURN_IF_ERROR(status);
  DRACO_RETURN_IF_ERROR(other_status);
  if (both && other_coded.bytes() < coded.bytes()) {
    predictor = other;
    coded = std::move(other_coded);
  }

  // The attributes' chunks (codec/attribute_encoder.h), from the levels as the decoder will have them.
  AttributeLevels levels;
  for (size_t j = 0; j <= num_levels; ++j) {
    levels.meshes.push_back(j < num_levels ? &records[j].coarse : &finest);
    // Without the update step the decoder's positions are the analysed ones; with it, the lifted ones.
    levels.positions.push_back(j == num_levels            ? &finest_values
                               : options.lifting && j > 0 ? &coded.lifted[j]
                                                          : &records[j].coarse_values);
    if (j < num_levels) {
      levels.codes.push_back(&records[j].coarse_codes);
      levels.parents.push_back(&records[j].parents);
    }
  }
  // For every corner of the finest level, the clean-up's corner it is: where its attribute values and
  // (for the reversed faces) its face's turn are.
  std::vector<uint32_t> finest_input_corners;
  if (!attributes.descriptors.empty() || !reversed.empty()) {
    auto match = FinestInputCorners(finest, finest_input_vertex, table);
    if (!match.ok()) return Error("the finest level does not match the input: " + match.status().error_msg_string());
    finest_input_corners = std::move(match).value();
  }
  levels.finest_input_corners = &finest_input_corners;
  auto attribute_chunks = EncodeAttributes(attributes, features, levels);
  if (!attribute_chunks.ok()) {
    return Error("the attributes cannot be coded: " + attribute_chunks.status().error_msg_string());
  }
  AttributeChunks chunks = std::move(attribute_chunks).value();
  for (size_t j = 0; j < num_levels; ++j) {
    for (auto &chunk : chunks.levels[j]) coded.chunks[j].push_back(std::move(chunk));
  }

  // The faces the clean-up turned round, in the finest level's order (codec/reversed_faces.h).
  std::vector<uint8_t> reversed_bytes;
  if (!reversed.empty()) {
    std::vector<uint8_t> finest_reversed(finest.num_faces());
    for (uint32_t f = 0; f < finest.num_faces(); ++f) finest_reversed[f] = reversed[finest_input_corners[3 * f] / 3];
    reversed_bytes = EncodeReversedFaces(finest, finest_reversed);
    if (num_levels > 0) coded.chunks.back().push_back(reversed_bytes);
  }

  return AssembleStream(h, table, params, features, options, predictor, base_bytes, base_low_bytes,
                        attributes.descriptors, chunks.base, chunks.bytes, coded,
                        reversed.empty() ? nullptr : &reversed_bytes, base_compression_level, base_vertices, stats);
}

// 0.7 on: tangents after every other attribute, each predicted with the mesh's first texture coordinates
// (two quantized components; glTF's normal textures use TEXCOORD_0 unless told otherwise) and its first
// normals, when it has them (AttributeDescriptor::uv_reference, normal_reference).
void ReferenceTangentSources(std::vector<QuantizedAttribute> *attributes) {
  using GA = draco::GeometryAttribute;
  std::stable_partition(attributes->begin(), attributes->end(),
                        [](const QuantizedAttribute &a) { return a.descriptor.type != GA::TANGENT; });
  uint8_t uv = 0, normal = 0;
  for (size_t i = 0; i < attributes->size(); ++i) {
    AttributeDescriptor &d = (*attributes)[i].descriptor;
    if (uv == 0 && d.type == GA::TEX_COORD && d.transform == AttributeTransform::kQuantization && d.components == 2) {
      uv = static_cast<uint8_t>(i + 1);
    }
    if (normal == 0 && d.type == GA::NORMAL && d.transform == AttributeTransform::kOctahedron) {
      normal = static_cast<uint8_t>(i + 1);
    }
    if (d.type == GA::TANGENT && d.transform == AttributeTransform::kQuantization && d.components >= 3) {
      d.uv_reference = uv;
      d.normal_reference = uv != 0 ? normal : 0;
    }
  }
}

}  // namespace

HierarchyOptions CodecHierarchyOptions() {
  HierarchyOptions options;
  options.min_merged_fraction = 0.2;
  options.stall_retries = 0;
  options.level.part_faces = kCodecPartFaces;
  return options;
}

draco::StatusOr<std::vector<uint8_t>> Encode(const draco::Mesh &input, const EncoderOptions &requested,
                                             EncoderStats *stats) {
  EncoderOptions options = requested;
  if ((options.compression_level < 0 || options.compression_level > 10) &&
      options.compression_level != EncoderOptions::kAutoCompressionLevel) {
    return Error("compression level must be 0 to 10 (or automatic)");
  }
  if (options.threads < 1) return Error("threads must be 1 or more");
  // What Draco's edgebreaker keeps of the input (faces with a repeated vertex dropped, non-manifold places
  // split), quantized over the input's own range as Draco quantizes it.
  Clock::time_point start = Clock::now();
  if (options.format_minor < 4 || options.format_minor > kVersionMinor) {
    return Error("the encoder writes format 0.4 to 0." + std::to_string(kVersionMinor));
  }
  DRACO_ASSIGN_OR_RETURN(const FormatFeatures features,
                         FeaturesOfVersion(kVersionMajor, static_cast<uint8_t>(options.format_minor)));
  // The update the format has: the weighted one from 0.7 on.
  options.weighted_update = options.lifting && options.weighted_update && features.weighted_update;
  // The attributes besides the positions, quantized as Draco quantizes them (formats before 0.6: none).
  std::vector<draco::GeometryAttribute::Type> dropped;
  std::vector<QuantizedAttribute> quantized;
  if (features.attributes) {
    DRACO_ASSIGN_OR_RETURN(quantized, QuantizeAttributes(input, options.attribute_bits, &dropped));
    if (quantized.size() > kMaxAttributes) {
      return Error("the mesh has " + std::to_string(quantized.size()) +
                   " attributes besides its positions, more than " + std::to_string(kMaxAttributes));
    }
    if (features.attribute_references) ReferenceTangentSources(&quantized);
  } else {
    for (int32_t i = 0; i < input.num_attributes(); ++i) {
      const draco::GeometryAttribute::Type type = input.attribute(i)->attribute_type();
      if (type != draco::GeometryAttribute::POSITION) dropped.push_back(type);
    }
  }
  CleanupStats cleanup;
  CleanupOptions cleanup_options;
  cleanup_options.orient_faces = features.reversed_faces;
  cleanup_options.input_corners = !quantized.empty();
  DRACO_ASSIGN_OR_RETURN(CleanedMesh cleaned, CleanUpAsDraco(input, cleanup_options, &cleanup));
  const IndexedMesh &mesh = cleaned.mesh;
  const std::vector<uint32_t> &input_corners = cleaned.input_corners;
  const std::vector<uint8_t> &reversed = cleaned.reversed;
  EncoderAttributes attributes;
  for (QuantizedAttribute &q : quantized) {
    std::vector<uint32_t> corner_values(input_corners.size());
    for (size_t c = 0; c < input_corners.size(); ++c) {
      const draco::PointIndex p = input.face(draco::FaceIndex(input_corners[c] / 3))[input_corners[c] % 3];
      corner_values[c] = q.point_value[p.value()];
    }
    attributes.descriptors.push_back(q.descriptor);
    attributes.values.push_back(std::move(q.values));
    attributes.corner_values.push_back(std::move(corner_values));
  }
  quantized.clear();
  DRACO_ASSIGN_OR_RETURN(const QuantizationParams params, ComputeQuantization(input, options.quantization_bits));
  DRACO_ASSIGN_OR_RETURN(const std::vector<IntPosition> values, Quantize(params, mesh.positions));
  auto table_or = CornerTable::Create(static_cast<uint32_t>(mesh.positions.size()), mesh.faces, options.threads);
  if (!table_or.ok())
    return Error("Draco's clean-up left a mesh this codec cannot take: " + table_or.status().error_msg_string());
  const CornerTable table = std::move(table_or).value();
  const double cleanup_seconds = SecondsSince(start);
  double hierarchy_seconds = 0, coding_seconds = 0;

  using Drop = EncoderOptions::DropCoarseLevels;
  const bool try_dropping =
      options.drop_costly_coarse_levels == Drop::kAlways ||
      (options.drop_costly_coarse_levels == Drop::kSmallMeshes && table.num_faces() <= EncoderOptions::kSmallMeshFaces);
  // The stream of one hierarchy, without the coarse levels that cost more than they save on the base
  // where try_dropping (kept only when the stream gets smaller).
  auto encode_hierarchy = [&](const Hierarchy &h, EncoderStats *out) -> draco::StatusOr<std::vector<uint8_t>> {
    DRACO_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes,
                           EncodeHierarchy(h, table, params, values, attributes, reversed, features, options, out));
    if (!try_dropping) return bytes;
    DRACO_ASSIGN_OR_RETURN(const size_t drop,
                           CoarseLevelsToDrop(h, table, values, options.compression_level, BaseLowBits(params.bits),
                                              out->header_bytes, out->total_bytes, out->prefix_bytes));
    if (drop == 0) return bytes;
    EncoderStats shorter_stats;
    DRACO_ASSIGN_OR_RETURN(std::vector<uint8_t> shorter,
                           EncodeHierarchy(WithoutCoarsestLevels(h, drop, table), table, params, values, attributes,
                                           reversed, features, options, &shorter_stats));
    if (shorter.size() >= bytes.size()) return bytes;
    *out = std::move(shorter_stats);
    return shorter;
  };
  using Near = EncoderOptions::NearMidpoints;
  HierarchyOptions hierarchy_options = options.hierarchy;
  hierarchy_options.level.threads = options.threads;
  HierarchyOptions near_options = hierarchy_options;
  near_options.level.split_offset_limit = EncoderOptions::kNearMidpointLimit;
  EncoderStats local;
  EncoderStats &out_stats = stats != nullptr ? *stats : local;
  start = Clock::now();
  const Hierarchy h =
      BuildHierarchy(table, options.near_midpoints == Near::kAlways ? near_options : hierarchy_options, &values);
  const uint32_t far_split_percent = FarSplitPercent(h, values, options.threads);
  hierarchy_seconds += SecondsSince(start);
  start = Clock::now();
  DRACO_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, encode_hierarchy(h, &out_stats));
  coding_seconds += SecondsSince(start);
  out_stats.near_midpoints = options.near_midpoints == Near::kAlways;
  if (options.near_midpoints == Near::kAuto && far_split_percent >= EncoderOptions::kFarSplitPercent) {
    start = Clock::now();
    const Hierarchy near = BuildHierarchy(table, near_options, &values);
    hierarchy_seconds += SecondsSince(start);
    start = Clock::now();
    EncoderStats near_stats;
    DRACO_ASSIGN_OR_RETURN(std::vector<uint8_t> near_bytes, encode_hierarchy(near, &near_stats));
    coding_seconds += SecondsSince(start);
    bool take_near = near_bytes.size() < bytes.size();
    const auto progressive = [&](const EncoderStats &s) {
      return s.levels >= EncoderOptions::kProgressiveLevels &&
             uint64_t{s.base_faces} * EncoderOptions::kProgressiveBaseDivisor <= table.num_faces();
    };
    if (options.drop_costly_coarse_levels != Drop::kAlways && progressive(near_stats) != progressive(out_stats)) {
      const bool near_progressive = progressive(near_stats);
      const uint64_t kept = near_progressive ? near_bytes.size() : bytes.size();
      const uint64_t other = near_progressive ? bytes.size() : near_bytes.size();
      if (kept * 100 <= other * (100 + EncoderOptions::kProgressiveCostPercent)) take_near = near_progressive;
    }
    if (take_near) {
      bytes = std::move(near_bytes);
      out_stats = std::move(near_stats);
      out_stats.near_midpoints = true;
    }
  }
  out_stats.cleanup = cleanup;
  out_stats.dropped_attributes = std::move(dropped);
  out_stats.far_split_percent = far_split_percent;
  out_stats.cleanup_seconds = cleanup_seconds;
  out_stats.hierarchy_seconds = hierarchy_seconds;
  out_stats.coding_seconds = coding_seconds;
  return bytes;
}

}  // namespace draco_iwavelet
