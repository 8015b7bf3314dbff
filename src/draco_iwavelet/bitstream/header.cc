#include "draco_iwavelet/bitstream/header.h"

#include <cmath>
#include <cstring>
#include <string>

#include "draco/attributes/geometry_attribute.h"
#include "draco/core/draco_types.h"

namespace draco_iwavelet {
namespace {

draco::Status Failure(StreamError kind, const std::string &message, StreamError *error) {
  *error = kind;
  const draco::Status::Code code =
      kind == StreamError::kUnsupportedVersion ? draco::Status::UNSUPPORTED_VERSION : draco::Status::DRACO_ERROR;
  return draco::Status(code, "iwavelet stream: " + message);
}

}  // namespace

void WriteHeader(const StreamHeader &header, ByteWriter *out) {
  out->PutBytes(kMagic, 4);
  out->PutU8(header.version_major);
  out->PutU8(header.version_minor);
  out->PutU8(header.quantization_bits);
  out->PutU8(header.predictor);
  out->PutU8(!header.lifting ? 0 : header.weighted_update ? 2 : 1);
  if (header.version_minor >= 5) out->PutU8(header.flags);
  for (const float o : header.origin) out->PutF32(o);
  out->PutF32(header.range);
  out->PutVarint(header.num_vertices);
  out->PutVarint(header.num_faces);
  out->PutVarint(header.num_levels);
  if (header.version_minor < 6) return;
  out->PutVarint(header.attributes.size());
  for (const AttributeDescriptor &a : header.attributes) {
    out->PutU8(a.type);
    out->PutU8(a.data_type);
    out->PutU8(a.components);
    out->PutU8(a.normalized ? 1 : 0);
    out->PutVarint(a.unique_id);
    out->PutU8(static_cast<uint8_t>(a.transform));
    out->PutU8(a.bits);
    if (a.transform == AttributeTransform::kQuantization) {
      for (int i = 0; i < a.components; ++i) out->PutF32(a.min[i]);
      out->PutF32(a.range);
    }
    if (header.version_minor >= 7 && a.type == draco::GeometryAttribute::TANGENT) {
      out->PutU8(a.uv_reference);
      out->PutU8(a.normal_reference);
    }
  }
}

bool IsCodedDataType(uint8_t data_type) {
  switch (data_type) {
    case draco::DT_INT8:
    case draco::DT_UINT8:
    case draco::DT_INT16:
    case draco::DT_UINT16:
    case draco::DT_INT32:
    case draco::DT_UINT32:
    case draco::DT_FLOAT32:
    case draco::DT_BOOL:
      return true;
    default:
      return false;
  }
}

// The attribute list of 0.6 on; each descriptor checked on its own.
static draco::Status ReadAttributes(ByteReader *in, StreamHeader *h, StreamError *error) {
  const auto truncated = [error] { return Failure(StreamError::kTruncated, "truncated header", error); };
  const auto corrupt = [error](size_t i, const std::string &what) {
    return Failure(StreamError::kCorrupt, "attribute " + std::to_string(i) + ": " + what, error);
  };
  uint64_t count = 0;
  if (in->MalformedVarint()) return Failure(StreamError::kCorrupt, "a malformed attribute count", error);
  if (!in->GetVarint(&count)) return truncated();
  if (count > kMaxAttributes) {
    return Failure(StreamError::kOverLimit,
                   "declares " + std::to_string(count) + " attributes, more than " + std::to_string(kMaxAttributes),
                   error);
  }
  h->attributes.resize(static_cast<size_t>(count));
  for (size_t i = 0; i < h->attributes.size(); ++i) {
    AttributeDescriptor &a = h->attributes[i];
    uint8_t normalized = 0, transform = 0;
    uint64_t unique_id = 0;
    if (!in->GetU8(&a.type) || !in->GetU8(&a.data_type) || !in->GetU8(&a.components) || !in->GetU8(&normalized)) {
      return truncated();
    }
    if (in->MalformedVarint()) return corrupt(i, "a malformed unique id");
    if (!in->GetVarint(&unique_id) || !in->GetU8(&transform) || !in->GetU8(&a.bits)) return truncated();
    if (a.type == draco::GeometryAttribute::POSITION || a.type >= draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT) {
      return corrupt(i, "type " + std::to_string(a.type) + " is not an attribute this format codes");
    }
    if (!IsCodedDataType(a.data_type)) return corrupt(i, "data type " + std::to_string(a.data_type) + " not coded");
    if (a.components < 1 || a.components > 4) return corrupt(i, std::to_string(a.components) + " components");
    if (normalized > 1 || transform > 2 || unique_id > UINT32_MAX) return corrupt(i, "a field out of range");
    a.normalized = normalized == 1;
    a.unique_id = static_cast<uint32_t>(unique_id);
    for (size_t j = 0; j < i; ++j) {
      if (h->attributes[j].unique_id == a.unique_id)
        return corrupt(i, "the unique id of attribute " + std::to_string(j));
    }
    a.transform = static_cast<AttributeTransform>(transform);
    const bool is_float = a.data_type == draco::DT_FLOAT32;
    switch (a.transform) {
      case AttributeTransform::kNone:
        if (a.bits != 0) return corrupt(i, "bits without a transform");
        break;
      case AttributeTransform::kQuantization:
        if (!is_float || a.bits < 1 || a.bits > 30) return corrupt(i, "a quantization that Draco does not make");
        for (int c = 0; c < a.components; ++c) {
          if (!in->GetF32(&a.min[c])) return truncated();
        }
        if (!in->GetF32(&a.range)) return truncated();
        for (int c = 0; c < a.components; ++c) {
          if (!std::isfinite(a.min[c])) return corrupt(i, "quantization parameters are not finite");
        }
        if (!std::isfinite(a.range)) return corrupt(i, "quantization parameters are not finite");
        break;
      case AttributeTransform::kOctahedron:
        if (!is_float || a.components != 3 || a.bits < 2 || a.bits > 30) {
          return corrupt(i, "an octahedral transform that Draco does not make");
        }
        break;
    }
    if (h->features.attribute_references && a.type == draco::GeometryAttribute::TANGENT) {
      if (!in->GetU8(&a.uv_reference) || !in->GetU8(&a.normal_reference)) return truncated();
      if (a.uv_reference > i || a.normal_reference > i) return corrupt(i, "a reference to a later attribute");
      if (a.uv_reference != 0) {
        const AttributeDescriptor &uv = h->attributes[a.uv_reference - 1];
        if (uv.type != draco::GeometryAttribute::TEX_COORD || uv.transform != AttributeTransform::kQuantization ||
            uv.components != 2) {
          return corrupt(i, "its texture coordinates are not two quantized components");
        }
      }
      if (a.normal_reference != 0) {
        const AttributeDescriptor &normal = h->attributes[a.normal_reference - 1];
        if (normal.type != draco::GeometryAttribute::NORMAL || normal.transform != AttributeTransform::kOctahedron) {
          return corrupt(i, "its normals are not octahedral");
        }
      }
    }
  }
  return draco::OkStatus();
}

draco::Status ReadHeader(ByteReader *in, StreamHeader *header, StreamError *error) {
  const auto truncated = [error] { return Failure(StreamError::kTruncated, "truncated header", error); };
  StreamHeader h;
  uint8_t magic[4];
  for (uint8_t &c : magic) {
    if (!in->GetU8(&c)) return truncated();
  }
  if (std::memcmp(magic, kMagic, 4) != 0) {
    return Failure(StreamError::kBadMagic, "not an iwavelet stream (wrong magic)", error);
  }
  if (!in->GetU8(&h.version_major) || !in->GetU8(&h.version_minor)) return truncated();
  auto features = FeaturesOfVersion(h.version_major, h.version_minor);
  if (!features.ok()) return Failure(StreamError::kUnsupportedVersion, features.status().error_msg_string(), error);
  h.features = features.value();
  uint8_t lifting = 0;
  if (!in->GetU8(&h.quantization_bits) || !in->GetU8(&h.predictor) || !in->GetU8(&lifting)) return truncated();
  if (h.quantization_bits < 1 || h.quantization_bits > 30) {
    return Failure(StreamError::kCorrupt, "quantization bits " + std::to_string(h.quantization_bits) + " out of range",
                   error);
  }
  if (h.predictor > 1) return Failure(StreamError::kCorrupt, "unknown predictor " + std::to_string(h.predictor), error);
  if (lifting > (h.features.weighted_update ? 2 : 1)) {
    return Failure(StreamError::kCorrupt, "unknown lifting mode " + std::to_string(lifting), error);
  }
  h.lifting = lifting != 0;
  h.weighted_update = lifting == 2;
  if (h.features.level_frames) {
    if (!in->GetU8(&h.flags)) return truncated();
    if ((h.flags & ~KnownFlags(h.features)) != 0) {
      return Failure(StreamError::kUnsupportedVersion, "unknown header flags " + std::to_string(h.flags), error);
    }
  }
  for (float &o : h.origin) {
    if (!in->GetF32(&o)) return truncated();
  }
  if (!in->GetF32(&h.range)) return truncated();
  for (const float v : {h.origin[0], h.origin[1], h.origin[2], h.range}) {
    if (!std::isfinite(v)) return Failure(StreamError::kCorrupt, "quantization parameters are not finite", error);
  }
  for (uint64_t *count : {&h.num_vertices, &h.num_faces, &h.num_levels}) {
    if (in->MalformedVarint()) return Failure(StreamError::kCorrupt, "a malformed count in the header", error);
    if (!in->GetVarint(count)) return truncated();
  }
  if (h.num_levels > kMaxLevels) {
    return Failure(StreamError::kOverLimit,
                   "declares " + std::to_string(h.num_levels) + " levels, more than " + std::to_string(kMaxLevels),
                   error);
  }
  if (h.features.attributes) DRACO_RETURN_IF_ERROR(ReadAttributes(in, &h, error));
  *header = h;
  *error = StreamError::kNone;
  return draco::OkStatus();
}

}  // namespace draco_iwavelet
