#include "obspace/util/tensor_archive.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

namespace obspace {
namespace {

constexpr char kMagic[8] = {'O', 'B', 'S', 'A', 'R', 'C', 'H', '1'};
constexpr int kVersion = 1;

static_assert(std::endian::native == std::endian::little, "the archive format is little-endian");

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          out += fmt::format("\\u{:04x}", c);
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

size_t Width(const std::string& dtype) {
  if (dtype == "f32") return 4;
  if (dtype == "f64" || dtype == "i64") return 8;
  if (dtype == "u8") return 1;
  return 0;
}

uint64_t ReadU64(const std::string& b, size_t at) {
  uint64_t v = 0;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}

template <typename T>
std::vector<T> Decode(const std::string& bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

}  // namespace

uint32_t Crc32(std::string_view bytes) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void TensorArchive::Put(const std::string& name, const char* dtype, const void* data, size_t count, size_t width) {
  Array a;
  a.dtype = dtype;
  a.bytes.assign(static_cast<const char*>(data), count * width);
  arrays_[name] = std::move(a);
}

const TensorArchive::Array& TensorArchive::Get(const std::string& name, const char* dtype) const {
  const auto it = arrays_.find(name);
  if (it == arrays_.end()) throw ArchiveError("the " + kind_ + " has no array '" + name + "'");
  if (it->second.dtype != dtype) {
    throw ArchiveError("the " + kind_ + "'s array '" + name + "' is " + it->second.dtype + ", not " + dtype);
  }
  return it->second;
}

std::string TensorArchive::Text(const std::string& name) const {
  const auto it = texts_.find(name);
  if (it == texts_.end()) throw ArchiveError("the " + kind_ + " has no text '" + name + "'");
  return it->second;
}
std::vector<float> TensorArchive::F32(const std::string& name) const { return Decode<float>(Get(name, "f32").bytes); }
std::vector<double> TensorArchive::F64(const std::string& name) const { return Decode<double>(Get(name, "f64").bytes); }
std::vector<int64_t> TensorArchive::I64(const std::string& name) const { return Decode<int64_t>(Get(name, "i64").bytes); }
std::string TensorArchive::Bytes(const std::string& name) const { return Get(name, "u8").bytes; }

std::string TensorArchive::Serialize() const {
  std::string data;
  std::string arrays;
  for (const auto& [name, a] : arrays_) {
    while (data.size() % 8) data.push_back('\0');
    arrays += fmt::format("{}{}: {{\"dtype\": \"{}\", \"count\": {}, \"offset\": {}}}", arrays.empty() ? "" : ", ",
                          JsonString(name), a.dtype, a.bytes.size() / Width(a.dtype), data.size());
    data += a.bytes;
  }
  std::string texts;
  for (const auto& [name, t] : texts_) texts += (texts.empty() ? "" : ", ") + JsonString(name) + ": " + JsonString(t);
  const std::string header = fmt::format(
      "{{\"format\": \"obspace-archive\", \"version\": {}, \"kind\": {}, \"texts\": {{{}}}, \"arrays\": {{{}}}, "
      "\"data_bytes\": {}, \"crc32\": \"{:08x}\"}}",
      kVersion, JsonString(kind_), texts, arrays, data.size(), Crc32(data));
  std::string out(kMagic, 8);
  const uint64_t n = header.size();
  out.append(reinterpret_cast<const char*>(&n), 8);
  out += header;
  out += data;
  return out;
}

std::vector<std::string> TensorArchive::Names() const {
  std::vector<std::string> out;
  for (const auto& [name, text] : texts_) out.push_back(name);
  for (const auto& [name, array] : arrays_) out.push_back(name);
  std::sort(out.begin(), out.end());
  return out;
}

TensorArchive TensorArchive::Parse(const std::string& b, const std::string& path) {
  auto bad = [&](const std::string& why) -> ArchiveError {
    return ArchiveError("'" + path + "' is not a readable obspace archive (" + why + ")");
  };
  if (b.size() < 16 || std::memcmp(b.data(), kMagic, 8) != 0) {
    if (b.size() >= 2 && b[0] == 'P' && b[1] == 'K') {
      throw bad("a LibTorch file of an older obspace; this version reads only its own format");
    }
    throw bad(b.size() < 16 ? "too short" : "no obspace magic");
  }
  const uint64_t hlen = ReadU64(b, 8);
  if (hlen > b.size() - 16) throw bad("truncated header");
  YAML::Node h;
  try {
    h = YAML::Load(b.substr(16, hlen));  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw bad(std::string("bad header: ") + e.what());
  }
  TensorArchive ar;
  try {
    if (h["format"].as<std::string>() != "obspace-archive") throw bad("not an obspace archive");
    const int version = h["version"].as<int>();
    if (version < 1) throw bad(fmt::format("bad format version {}", version));
    if (version > kVersion) throw bad(fmt::format("format version {} is newer than this build reads ({})", version, kVersion));
    ar.kind_ = h["kind"].as<std::string>();
    const uint64_t dbytes = h["data_bytes"].as<uint64_t>();
    if (b.size() - 16 - hlen != dbytes) {
      throw bad(fmt::format("truncated or padded: {} data bytes, the header says {}", b.size() - 16 - hlen, dbytes));
    }
    const std::string_view data(b.data() + 16 + hlen, dbytes);
    if (fmt::format("{:08x}", Crc32(data)) != h["crc32"].as<std::string>()) throw bad("checksum mismatch");
    for (const auto& kv : h["texts"]) ar.texts_[kv.first.as<std::string>()] = kv.second.as<std::string>();
    for (const auto& kv : h["arrays"]) {
      Array a;
      a.dtype = kv.second["dtype"].as<std::string>();
      const size_t w = Width(a.dtype);
      const uint64_t count = kv.second["count"].as<uint64_t>(), off = kv.second["offset"].as<uint64_t>();
      if (w == 0 || off > dbytes || count > (dbytes - off) / w) throw bad("bad array '" + kv.first.as<std::string>() + "'");
      a.bytes.assign(data.data() + off, count * w);
      ar.arrays_[kv.first.as<std::string>()] = std::move(a);
    }
  } catch (const YAML::Exception& e) {
    throw bad(std::string("bad header: ") + e.what());
  }
  return ar;
}

TensorArchive TensorArchive::ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ArchiveError("cannot read '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return Parse(ss.str(), path);
}

}  // namespace obspace
