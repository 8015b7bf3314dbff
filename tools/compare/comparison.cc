#include "tools/compare/comparison.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <thread>

#include "draco/compression/decode.h"
#include "draco/compression/encode.h"
#include "draco/io/mesh_io.h"
#include "draco_iwavelet/iwavelet.h"
#include "draco_iwavelet/iwavelet_tuning.h"
#include "draco_iwavelet/mesh/draco_conversion.h"
#include "testdata/draco_reference.h"
#include "tools/compare/lod_anchor.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

// Median wall time of `runs` calls after one warm-up call, in milliseconds.
template <class Fn>
double MedianMs(int runs, Fn fn) {
  fn();
  std::vector<double> t;
  for (int i = 0; i < std::max(1, runs); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// The input as draco_encoder sees it with --skip NORMAL --skip TEX_COORD --skip GENERIC: every attribute
// but the positions deleted, then points that only differed in those attributes merged.
std::unique_ptr<draco::Mesh> PositionsOnly(const draco::Mesh &mesh) {
  auto out = std::make_unique<draco::Mesh>();
  out->Copy(mesh);
  bool deleted = false;
  for (int i = out->num_attributes() - 1; i >= 0; --i) {
    if (out->attribute(i)->attribute_type() != draco::GeometryAttribute::POSITION) {
      out->DeleteAttribute(i);
      deleted = true;
    }
  }
  if (deleted) out->DeduplicatePointIds();
  return out;
}

draco::StatusOr<std::vector<char>> DracoEncode(const draco::Mesh &mesh, int qp, int cl) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
  encoder.SetSpeedOptions(10 - cl, 10 - cl);
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(mesh, &buffer));
  return std::vector<char>(buffer.data(), buffer.data() + buffer.size());
}

// The same mesh with every position value replaced by the first: what Draco then writes is (almost only)
// its connectivity.
std::unique_ptr<draco::Mesh> FlatCopy(const draco::Mesh &mesh) {
  auto out = std::make_unique<draco::Mesh>();
  out->Copy(mesh);
  draco::PointAttribute *pos = out->attribute(out->GetNamedAttributeId(draco::GeometryAttribute::POSITION));
  std::vector<uint8_t> first(pos->byte_stride());
  pos->GetValue(draco::AttributeValueIndex(0), first.data());
  for (uint32_t i = 1; i < pos->size(); ++i) pos->SetAttributeValue(draco::AttributeValueIndex(i), first.data());
  return out;
}

draco::StatusOr<ErrorStats> MeasureError(const IndexedMesh &original, const IndexedMesh &decoded,
                                         const SurfaceDistanceOptions &options) {
  DRACO_ASSIGN_OR_RETURN(const SurfaceDistance d, ComputeSurfaceDistance(decoded, original, options));
  ErrorStats e;
  e.max = d.a_to_b.max;
  e.rms = std::max(d.a_to_b.rms, d.b_to_a.rms);
  e.hausdorff = d.hausdorff;
  return e;
}

using GA = draco::GeometryAttribute;

// This codec's Draco level for its base mesh, when the options set one (else the encoder's default), and
// its update step.
void SetBaseLevel(const CompareOptions &options, Encoder *encoder) {
  if (options.compression_level != EncodeOptions::kAutoCompressionLevel) {
    encoder->SetSpeedOptions(10 - options.compression_level, 10 - options.compression_level);
  }
  if (options.lifting) {
    Encoder::Tuning tuning;
    tuning.lifting = true;
    tuning.weighted_update = options.weighted_update;
    encoder->SetTuning(tuning);
  }
}

// Draco's stream of a mesh with its attributes: positions at the qp, every float attribute type with bits
// above 0 quantized at those bits (TANGENT, JOINTS, WEIGHTS by their in-memory types, which Draco's
// encoder honours), those at 0 left unquantized (Draco then codes the floats exactly).
draco::StatusOr<std::vector<char>> DracoEncodeWithAttributes(const draco::Mesh &mesh, const CompareOptions &options,
                                                             int cl) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(GA::POSITION, options.quantization_bits);
  for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) {
    if (options.attribute_bits[type] > 0) {
      encoder.SetAttributeQuantization(static_cast<GA::Type>(type), options.attribute_bits[type]);
    }
  }
  encoder.SetSpeedOptions(10 - cl, 10 - cl);
  draco::EncoderBuffer buffer;
  DRACO_RETURN_IF_ERROR(encoder.EncodeMeshToBuffer(mesh, &buffer));
  return std::vector<char>(buffer.data(), buffer.data() + buffer.size());
}

std::string DataTypeName(draco::DataType type) {
  static const char *const kNames[] = {"invalid", "int8",  "uint8",  "int16",   "uint16",  "int32",
                                       "uint32",  "int64", "uint64", "float32", "float64", "bool"};
  return type >= 0 && type < static_cast<int>(sizeof(kNames) / sizeof(kNames[0])) ? kNames[type] : "?";
}

int BitsOf(const CompareOptions &options, GA::Type type) {
  return type > GA::POSITION && type < GA::NAMED_ATTRIBUTES_COUNT ? options.attribute_bits[type] : 0;
}

// The mesh with its attributes besides the positions, on both codecs: bytes with every attribute, per
// attribute, the check against Draco's decode and the errors. Nothing to do (bytes_with_attributes =
// bytes) for a mesh of positions only.
draco::Status MeasureAttributes(const draco::Mesh &input, const CompareOptions &options, MeshComparison *out) {
  std::array<int, GA::NAMED_ATTRIBUTES_COUNT + 1> of_type{};
  std::vector<int> measured;  // the ids of the attributes the settings keep
  for (int id = 0; id < input.num_attributes(); ++id) {
    const draco::PointAttribute &a = *input.attribute(id);
    if (a.attribute_type() == GA::POSITION) continue;
    AttributeResult r;
    r.id = id;
    r.type = a.attribute_type();
    const int k = of_type[std::clamp<int>(r.type, 0, GA::NAMED_ATTRIBUTES_COUNT)]++;
    r.name = AttributeTypeName(r.type) + (k > 0 ? "_" + std::to_string(k) : "");
    r.values = DataTypeName(a.data_type()) + " x" + std::to_string(a.num_components());
    r.is_float = a.data_type() == draco::DT_FLOAT32 || a.data_type() == draco::DT_FLOAT64;
    r.bits = BitsOf(options, r.type);
    r.dropped = r.bits < 0;
    r.bytes.assign(out->codecs.size(), 0);
    if (!r.dropped) measured.push_back(id);
    out->attributes.push_back(std::move(r));
  }
  if (out->attributes.empty()) {
    for (CodecResult &c : out->codecs) {
      c.bytes_with_attributes = c.bytes;
      c.attributes_lossless = c.lossless;
    }
    return draco::OkStatus();
  }

  // Draco: the copy it codes (the dropped types removed, the mesh's own compression options off, so that
  // the settings decide), then that copy without each attribute in turn.
  draco::Mesh coded;
  coded.Copy(input);
  coded.SetCompressionEnabled(false);
  bool removed = false;
  for (int id = coded.num_attributes() - 1; id >= 0; --id) {
    const GA::Type type = coded.attribute(id)->attribute_type();
    if (type != GA::POSITION && BitsOf(options, type) < 0) {
      coded.DeleteAttribute(id);
      removed = true;
    }
  }
  if (removed) coded.DeduplicatePointIds();
  std::vector<std::vector<double>> reference;  // Draco cl 10's corner tuples
  for (const int cl : {10, 7}) {
    const size_t c = cl == 7 ? 1 : 2;
    CodecResult &r = out->codecs[c];
    DRACO_ASSIGN_OR_RETURN(const std::vector<char> all, DracoEncodeWithAttributes(coded, options, cl));
    r.bytes_with_attributes = all.size();
    for (AttributeResult &a : out->attributes) {
      if (a.dropped) continue;
      draco::Mesh without;
      without.Copy(coded);
      const int id = without.GetAttributeIdByUniqueId(input.attribute(a.id)->unique_id());
      if (id < 0) return Error(a.name + ": not in the copy for Draco");
      without.DeleteAttribute(id);
      without.DeduplicatePointIds();
      DRACO_ASSIGN_OR_RETURN(const std::vector<char> fewer, DracoEncodeWithAttributes(without, options, cl));
      a.bytes[c] = static_cast<int64_t>(all.size()) - static_cast<int64_t>(fewer.size());
      r.attribute_bytes += a.bytes[c];
    }
    DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, DecodeWithDraco(all));
    DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> typed,
                           testdata::WithInputAttributeTypes(coded, *decoded));
    std::vector<std::vector<double>> tuples = testdata::CornerTuples(*typed);
    if (cl == 10) {
      reference = std::move(tuples);
      r.attributes_lossless = true;
    } else {
      r.attributes_lossless = tuples == reference;
    }
  }

  // This codec, given the whole input (it drops the types the settings drop).
  CodecResult &r = out->codecs[0];
  Encoder encoder;
  encoder.SetAttributeQuantization(GA::POSITION, options.quantization_bits);
  for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) {
    encoder.SetAttributeQuantization(static_cast<GA::Type>(type), options.attribute_bits[type]);
  }
  SetBaseLevel(options, &encoder);
  draco::EncoderBuffer encoded;
  const draco::Status status = encoder.EncodeMeshToBuffer(input, &encoded);
  if (!status.ok()) return Error("iwavelet encoder, with the attributes: " + status.error_msg_string());
  const EncodeStats &stats = encoder.last_stats();
  if (stats.attribute_bytes.size() != stats.attribute_types.size()) return Error("inconsistent encoder statistics");
  r.bytes_with_attributes = encoded.size();
  // The k-th coded attribute of a type is the k-th the settings keep of that type in the mesh's order.
  std::array<int, GA::NAMED_ATTRIBUTES_COUNT + 1> taken{};
  for (AttributeResult &a : out->attributes) {
    if (a.dropped) continue;
    const int want = taken[std::clamp<int>(a.type, 0, GA::NAMED_ATTRIBUTES_COUNT)]++;
    int seen = 0;
    size_t k = 0;
    while (k < stats.attribute_types.size() && (stats.attribute_types[k] != a.type || seen++ != want)) ++k;
    if (k == stats.attribute_types.size()) return Error(a.name + ": not coded by the iwavelet encoder");
    a.bytes[0] = static_cast<int64_t>(stats.attribute_bytes[k]);
    r.attribute_bytes += a.bytes[0];
  }
  const auto *data = reinterpret_cast<const uint8_t *>(encoded.data());
  auto decoded = Decoder().Decode(data, encoded.size());
  if (!decoded.ok()) return Error("iwavelet decoder, with the attributes: " + decoded.status().error_msg_string());
  r.attributes_lossless = testdata::CornerTuples(*decoded.value()) == reference;

  // The errors, of this codec's decode, on the grid of its positions.
  DRACO_ASSIGN_OR_RETURN(const StreamInfo info, Inspect(data, encoded.size()));
  QuantizationParams grid;
  grid.bits = info.quantization_bits;
  for (int i = 0; i < 3; ++i) grid.origin[i] = info.origin[i];
  grid.range = info.range;
  DRACO_ASSIGN_OR_RETURN(const AttributeErrors errors,
                         MeasureAttributeErrors(input, *decoded.value(), grid, measured, options.attribute_error));
  out->attribute_faces = errors.faces;
  size_t next = 0;
  for (AttributeResult &a : out->attributes) {
    if (!a.dropped) a.error = errors.errors.at(next++);
  }
  return draco::OkStatus();
}

std::string BaseName(const std::string &path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace

namespace {

draco::StatusOr<MeshComparison> Compare(const draco::Mesh &input, const std::string &name, const std::string &path,
                                        const CompareOptions &options) {
  const std::unique_ptr<draco::Mesh> mesh = PositionsOnly(input);
  auto original_or = FromDracoMesh(*mesh);
  if (!original_or.ok()) return Error("'" + path + "': " + original_or.status().error_msg_string());
  const IndexedMesh original = std::move(original_or).value();
  const int qp = options.quantization_bits;

  MeshComparison out;
  out.path = path;
  out.name = name;
  std::array<float, 3> lo = original.positions.empty() ? Position{} : original.positions[0], hi = lo;
  for (const Position &p : original.positions) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  out.diagonal = std::sqrt(double(hi[0] - lo[0]) * (hi[0] - lo[0]) + double(hi[1] - lo[1]) * (hi[1] - lo[1]) +
                           double(hi[2] - lo[2]) * (hi[2] - lo[2]));

  // Sizes and times first, one codec after the other on this thread; the error measurements (the slow
  // part) are collected as jobs and run on options.threads threads afterwards.
  std::vector<std::function<draco::Status()>> jobs;

  // Draco at cl 7 and cl 10; cl 10's decode is the reference of the lossless checks.
  std::vector<std::vector<PositionTriangle>> draco_triangles;
  out.codecs.resize(3);
  for (const int cl : {7, 10}) {
    CodecResult &r = out.codecs[cl == 7 ? 1 : 2];
    r.codec = "draco_cl" + std::to_string(cl);
    DRACO_ASSIGN_OR_RETURN(const std::vector<char> bytes, DracoEncode(*mesh, qp, cl));
    DRACO_ASSIGN_OR_RETURN(const std::vector<char> flat, DracoEncode(*FlatCopy(*mesh), qp, cl));
    r.bytes = bytes.size();
    r.connectivity_bytes = std::min(flat.size(), bytes.size());
    r.geometry_bytes = bytes.size() - r.connectivity_bytes;
    r.encode_ms = MedianMs(options.runs, [&] { (void)DracoEncode(*mesh, qp, cl); });
    r.decode_ms = MedianMs(options.runs, [&] { (void)DecodeWithDraco(bytes); });
    DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded_mesh, DecodeWithDraco(bytes));
    DRACO_ASSIGN_OR_RETURN(IndexedMesh decoded, FromDracoMesh(*decoded_mesh));
    draco_triangles.push_back(CanonicalTriangles(decoded));
    if (cl == 10) {
      out.vertices = static_cast<uint32_t>(decoded.positions.size());
      out.faces = static_cast<uint32_t>(decoded.faces.size());
    }
    jobs.push_back([&original, &r, &options, decoded = std::move(decoded)]() -> draco::Status {
      DRACO_ASSIGN_OR_RETURN(r.error, MeasureError(original, decoded, options.distance));
      return draco::OkStatus();
    });
  }
  const std::vector<PositionTriangle> &reference = draco_triangles[1];
  out.codecs[1].lossless = draco_triangles[0] == reference;
  out.codecs[2].lossless = true;

  // This codec.
  CodecResult &r = out.codecs[0];
  r.codec = "iwavelet";
  Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, qp);
  SetBaseLevel(options, &encoder);
  draco::EncoderBuffer encoded;
  const draco::Status encode_status = encoder.EncodeMeshToBuffer(*mesh, &encoded);
  if (!encode_status.ok()) return Error("'" + path + "': iwavelet encoder: " + encode_status.error_msg_string());
  const EncodeStats stats = encoder.last_stats();
  const std::vector<uint8_t> bytes(encoded.data(), encoded.data() + encoded.size());
  r.bytes = bytes.size();
  r.base_bytes = stats.base_bytes;
  r.connectivity_bytes = stats.connectivity_bytes;
  r.geometry_bytes = stats.geometry_bytes;
  out.levels = stats.levels;
  out.base_faces = stats.base_faces;
  r.encode_ms = MedianMs(options.runs, [&] {
    draco::EncoderBuffer again;
    (void)encoder.EncodeMeshToBuffer(*mesh, &again);
  });
  r.decode_ms = MedianMs(options.runs, [&] { (void)Decoder().Decode(bytes.data(), bytes.size()); });
  // This codec's decode of the whole stream, or of its first `level` levels, as an IndexedMesh.
  const auto decode = [&bytes](int level) -> draco::StatusOr<IndexedMesh> {
    Decoder decoder;
    decoder.SetMaxLevel(level);
    DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, decoder.Decode(bytes.data(), bytes.size()));
    return FromDracoMesh(*decoded);
  };
  {
    auto decoded = decode(-1);
    if (!decoded.ok()) return Error("'" + path + "': iwavelet decoder: " + decoded.status().error_msg_string());
    r.lossless = CanonicalTriangles(decoded.value()) == reference;
    jobs.push_back([&original, &r, &options, decoded = std::move(decoded).value()]() -> draco::Status {
      DRACO_ASSIGN_OR_RETURN(r.error, MeasureError(original, decoded, options.distance));
      return draco::OkStatus();
    });
  }

  // The attributes (their encodes are not timed).
  const draco::Status attributes = MeasureAttributes(input, options, &out);
  if (!attributes.ok()) return Error("'" + path + "': " + attributes.error_msg_string());

  // The rate-distortion points: this codec at every level of its stream (the prefix a decoder reads, and
  // the error of what it gives), Draco cl 10 at every qp of the range, and the anchor: meshoptimizer's LODs
  // of the original positions, each coded by Draco cl 10 at the qp (lod_anchor.h; none for small meshes).
  // Each job decodes for itself, so that only the meshes being measured are in memory (the LODs, small,
  // are simplified, coded and decoded here).
  // A job measuring this codec's stream cut at pp->bytes, as a loader that fetched that many decodes it:
  // every level they hold whole, and the one they cut short where they hold its connectivity (its details
  // as far as they go, DecodeOptions::partial_level).
  const auto cut_job = [&original, &options, &bytes](RdPoint *pp) -> std::function<draco::Status()> {
    return [&original, &options, &bytes, pp]() -> draco::Status {
      Decoder decoder;
      DecodeOptions decode_options;
      decode_options.partial_level = true;
      decoder.SetOptions(decode_options);
      DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded, decoder.DecodePrefix(bytes.data(), pp->bytes));
      DRACO_ASSIGN_OR_RETURN(const IndexedMesh cut_mesh, FromDracoMesh(*decoded));
      pp->setting = decoder.last_info().level;
      pp->partial = decoder.last_info().partial;
      pp->vertices = static_cast<uint32_t>(cut_mesh.positions.size());
      pp->faces = static_cast<uint32_t>(cut_mesh.faces.size());
      DRACO_ASSIGN_OR_RETURN(pp->error, MeasureError(original, cut_mesh, options.distance));
      return draco::OkStatus();
    };
  };
  if (options.rate_distortion) {
    const int draco_points = std::max(0, options.draco_rd_max_qp - options.draco_rd_min_qp + 1);
    const LodAnchorOptions lod_options;
    std::vector<CodedLod> lods;
    if (original.faces.size() >= lod_options.min_faces) {
      for (const int divisor : lod_options.divisors) {
        auto lod = CodeLod(original, divisor, qp, lod_options);
        if (!lod.ok()) return Error("'" + path + "': " + lod.status().error_msg_string());
        lods.push_back(std::move(lod).value());
      }
    }
    // The stream cut at each LOD's bytes, where they hold the base.
    size_t cuts = 0;
    for (const CodedLod &lod : lods) cuts += lod.draco.size() >= stats.level_end_bytes.at(0) ? 1 : 0;
    out.rate_distortion.resize(stats.levels + 1 + draco_points + lods.size() + cuts);
    size_t next_cut = stats.levels + 1 + draco_points + lods.size();
    for (uint32_t level = 0; level <= stats.levels; ++level) {
      RdPoint &p = out.rate_distortion[level];
      p.codec = "iwavelet";
      p.setting = static_cast<int>(level);
      p.bytes = stats.level_end_bytes.at(level);
      jobs.push_back([&, level]() -> draco::Status {
        auto at_level = decode(static_cast<int>(level));
        if (!at_level.ok())
          return Error("level " + std::to_string(level) + ": " + at_level.status().error_msg_string());
        RdPoint &q = out.rate_distortion[level];
        q.vertices = static_cast<uint32_t>(at_level.value().positions.size());
        q.faces = static_cast<uint32_t>(at_level.value().faces.size());
        DRACO_ASSIGN_OR_RETURN(q.error, MeasureError(original, at_level.value(), options.distance));
        return draco::OkStatus();
      });
    }
    for (int k = 0; k < draco_points; ++k) {
      RdPoint &p = out.rate_distortion[stats.levels + 1 + k];
      p.codec = "draco_cl10";
      p.setting = options.draco_rd_min_qp + k;
      jobs.push_back([&, pp = &p]() -> draco::Status {
        DRACO_ASSIGN_OR_RETURN(const std::vector<char> draco_bytes, DracoEncode(*mesh, pp->setting, 10));
        DRACO_ASSIGN_OR_RETURN(const std::unique_ptr<draco::Mesh> decoded_mesh, DecodeWithDraco(draco_bytes));
        DRACO_ASSIGN_OR_RETURN(const IndexedMesh decoded, FromDracoMesh(*decoded_mesh));
        pp->bytes = draco_bytes.size();
        pp->vertices = static_cast<uint32_t>(decoded.positions.size());
        pp->faces = static_cast<uint32_t>(decoded.faces.size());
        DRACO_ASSIGN_OR_RETURN(pp->error, MeasureError(original, decoded, options.distance));
        return draco::OkStatus();
      });
    }
    for (size_t k = 0; k < lods.size(); ++k) {
      RdPoint &p = out.rate_distortion[stats.levels + 1 + draco_points + k];
      p.codec = kLodCodec;
      p.setting = lods[k].lod.divisor;
      p.bytes = lods[k].draco.size();
      p.vertices = static_cast<uint32_t>(lods[k].decoded.positions.size());
      p.faces = static_cast<uint32_t>(lods[k].decoded.faces.size());
      p.sloppy = lods[k].lod.sloppy;
      jobs.push_back([&original, &options, pp = &p, decoded = std::move(lods[k].decoded)]() -> draco::Status {
        DRACO_ASSIGN_OR_RETURN(pp->error, MeasureError(original, decoded, options.distance));
        return draco::OkStatus();
      });
      // This codec's stream cut at the LOD's bytes, as a loader that fetched that many decodes it: every
      // level they hold whole, and the one they cut short where they hold its connectivity (its details
      // as far as they go, DecodeOptions::partial_level).
      if (p.bytes < stats.level_end_bytes.at(0)) continue;
      RdPoint &cut = out.rate_distortion[next_cut++];
      cut.codec = kCutCodec;
      cut.bytes = std::min(bytes.size(), p.bytes);
      jobs.push_back(cut_job(&cut));
    }
  }

  // Run the jobs; the first failure (in job order) is the result.
  const auto run = [&](const std::vector<std::function<draco::Status()>> &batch) -> draco::Status {
    std::vector<draco::Status> results(batch.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t j; (j = next.fetch_add(1)) < batch.size();) results[j] = batch[j]();
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < std::max(1, options.threads); ++t) threads.emplace_back(worker);
    worker();
    for (std::thread &t : threads) t.join();
    for (const draco::Status &status : results) {
      if (!status.ok()) return Error("'" + path + "': " + status.error_msg_string());
    }
    return draco::OkStatus();
  };
  DRACO_RETURN_IF_ERROR(run(jobs));
  if (options.rate_distortion) {
    // The stream cut at each of Draco's qp ladder's bytes too (known only now), where they hold the base
    // and are not the end of a level already measured: the ladder's budgets (lod_anchor.h,
    // ComparePointsWithPrefixes).
    std::vector<size_t> budgets;
    for (const RdPoint &p : out.rate_distortion) {
      if (p.codec != "draco_cl10" || p.bytes < stats.level_end_bytes.at(0) || p.bytes >= bytes.size()) continue;
      if (std::find(stats.level_end_bytes.begin(), stats.level_end_bytes.end(), p.bytes) ==
          stats.level_end_bytes.end()) {
        budgets.push_back(p.bytes);
      }
    }
    const size_t first = out.rate_distortion.size();
    out.rate_distortion.resize(first + budgets.size());
    std::vector<std::function<draco::Status()>> cuts;
    for (size_t k = 0; k < budgets.size(); ++k) {
      RdPoint &cut = out.rate_distortion[first + k];
      cut.codec = kCutCodec;
      cut.bytes = budgets[k];
      cuts.push_back(cut_job(&cut));
    }
    DRACO_RETURN_IF_ERROR(run(cuts));
  }
  return out;
}

}  // namespace

draco::StatusOr<MeshComparison> CompareMesh(const std::string &path, const CompareOptions &options) {
  auto read = ReadMeshFile(path);
  if (!read.ok()) return Error(read.status().error_msg_string());
  return Compare(*read.value(), BaseName(path), path, options);
}

draco::StatusOr<MeshComparison> CompareMesh(const draco::Mesh &mesh, const std::string &name,
                                            const CompareOptions &options) {
  return Compare(mesh, name, name, options);
}

}  // namespace draco_iwavelet
