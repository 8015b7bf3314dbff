// The kinds of failure a stream can have, beside the message of the draco::Status that reports it (as
// meshoptimizer's and zstd's decoders return distinct codes): a loader can tell a stream that is not
// ours from one that needs more bytes, and both from one that is damaged.
#ifndef DRACO_IWAVELET_BITSTREAM_STREAM_ERROR_H_
#define DRACO_IWAVELET_BITSTREAM_STREAM_ERROR_H_

#include <cstdint>

namespace draco_iwavelet {

enum class StreamError : uint8_t {
  kNone = 0,
  kBadMagic,            // the first four bytes are not "IWVL": not an iwavelet stream
  kUnsupportedVersion,  // a format version this decoder does not read, or an unknown header flag
  kTruncated,           // the stream ends inside the header, the base, or a level it needs
  kCorrupt,             // a part that is all there does not decode, or fails its checksum
  kOverLimit,           // it declares more faces (or levels) than the decoder's limit allows
  kTrailingBytes,       // bytes after the last level
  kInvalidArgument,     // a bad call: a null buffer, an option out of range
};

// "bad magic", "unsupported version", "truncated", "corrupt", "over a limit", "trailing bytes",
// "invalid argument"; "none" for kNone.
inline const char *StreamErrorName(StreamError error) {
  switch (error) {
    case StreamError::kNone:
      return "none";
    case StreamError::kBadMagic:
      return "bad magic";
    case StreamError::kUnsupportedVersion:
      return "unsupported version";
    case StreamError::kTruncated:
      return "truncated";
    case StreamError::kCorrupt:
      return "corrupt";
    case StreamError::kOverLimit:
      return "over a limit";
    case StreamError::kTrailingBytes:
      return "trailing bytes";
    case StreamError::kInvalidArgument:
      return "invalid argument";
  }
  return "unknown";
}

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_BITSTREAM_STREAM_ERROR_H_
