// The obspace archive: named flat arrays and texts in one file that needs no
// LibTorch and is readable from any language (docs/checkpoint.md):
//
//   bytes 0..7    magic "OBSARCH1"
//   bytes 8..15   header length H, uint64 little-endian
//   bytes 16..    header: H bytes of JSON (UTF-8):
//                 {"format": "obspace-archive", "version": 1, "kind": "...",
//                  "texts": {name: string, ...},
//                  "arrays": {name: {"dtype": "f32"|"f64"|"i64"|"u8",
//                                    "count": n, "offset": o}, ...},
//                  "data_bytes": D, "crc32": "xxxxxxxx"}
//   then          D bytes of data: each array at its offset (from the start
//                 of the data), little-endian, 8-byte aligned;
//                 crc32 (IEEE, as zlib) of those D bytes.
// Checkpoints and policies are archives (kind "checkpoint", "policy").
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace obspace {

// A file that is not a whole, intact archive (torn, truncated, corrupt,
// foreign), or an archive without an entry a reader needs.
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TensorArchive {
 public:
  explicit TensorArchive(std::string kind = "archive") : kind_(std::move(kind)) {}

  void PutText(const std::string& name, const std::string& text) { texts_[name] = text; }
  void PutF32(const std::string& name, std::span<const float> v) { Put(name, "f32", v.data(), v.size(), 4); }
  void PutF64(const std::string& name, std::span<const double> v) { Put(name, "f64", v.data(), v.size(), 8); }
  void PutI64(const std::string& name, std::span<const int64_t> v) { Put(name, "i64", v.data(), v.size(), 8); }
  void PutBytes(const std::string& name, const std::string& bytes) { Put(name, "u8", bytes.data(), bytes.size(), 1); }

  bool Has(const std::string& name) const { return texts_.count(name) || arrays_.count(name); }
  // Every entry's name, sorted.
  std::vector<std::string> Names() const;
  // Drops an entry (nothing when there is none).
  void Erase(const std::string& name) {
    texts_.erase(name);
    arrays_.erase(name);
  }
  // Readers throw ArchiveError naming the entry when it is missing or of
  // another type.
  std::string Text(const std::string& name) const;
  std::vector<float> F32(const std::string& name) const;
  std::vector<double> F64(const std::string& name) const;
  std::vector<int64_t> I64(const std::string& name) const;
  std::string Bytes(const std::string& name) const;
  const std::string& kind() const { return kind_; }

  // The whole file.
  std::string Serialize() const;
  // Parses a file's bytes; `path` names it in errors. Throws ArchiveError.
  static TensorArchive Parse(const std::string& bytes, const std::string& path);
  // Reads and parses a file. Throws ArchiveError (also for a missing file).
  static TensorArchive ReadFile(const std::string& path);

 private:
  struct Array {
    std::string dtype;
    std::string bytes;
  };
  void Put(const std::string& name, const char* dtype, const void* data, size_t count, size_t width);
  const Array& Get(const std::string& name, const char* dtype) const;

  std::string kind_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, Array> arrays_;
};

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32) of `bytes`.
uint32_t Crc32(std::string_view bytes);

}  // namespace obspace
