#pragma once
// Reading and rewriting the zip files LibTorch writes, to damage single entries of a real
// checkpoint in tests. Entries keep their bytes as stored (LibTorch deflates its code files);
// a replaced entry is written uncompressed. Only what small LibTorch files use: no zip64 sizes,
// no encryption.
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ilpo::test {

struct ZipEntry {
  std::string name;
  std::string data;     ///< as stored: deflated when method is 8
  uint32_t method = 0;  ///< 0 stored, 8 deflated
  uint32_t crc = 0;     ///< of the uncompressed contents (kept for unchanged deflated entries)
  uint32_t size = 0;    ///< uncompressed size (likewise)
  void replace(std::string contents) {
    data = std::move(contents);
    method = 0;
  }
};

namespace zip_detail {
inline uint32_t get(const std::string& b, size_t at, int bytes) {
  if (at + static_cast<size_t>(bytes) > b.size()) throw std::runtime_error("zip: out of range");
  uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(b[at + i]);
  return v;
}
inline void put(std::string& b, uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
}  // namespace zip_detail

/// The entries of a stored zip, in central-directory order.
inline std::vector<ZipEntry> read_stored_zip(const std::string& bytes) {
  using zip_detail::get;
  size_t end = std::string::npos;
  for (size_t at = bytes.size() >= 22 ? bytes.size() - 22 : 0; at != std::string::npos; --at) {
    if (get(bytes, at, 4) == 0x06054b50) {
      end = at;
      break;
    }
    if (at == 0) break;
  }
  if (end == std::string::npos) throw std::runtime_error("zip: no end of central directory");
  const uint32_t count = get(bytes, end + 10, 2);
  size_t at = get(bytes, end + 16, 4);
  std::vector<ZipEntry> entries;
  for (uint32_t i = 0; i < count; ++i) {
    if (get(bytes, at, 4) != 0x02014b50) throw std::runtime_error("zip: bad central entry");
    const uint32_t stored_size = get(bytes, at + 20, 4);
    const uint32_t name_length = get(bytes, at + 28, 2);
    const uint32_t skip = name_length + get(bytes, at + 30, 2) + get(bytes, at + 32, 2);
    const uint32_t local = get(bytes, at + 42, 4);
    ZipEntry entry;
    entry.name = bytes.substr(at + 46, name_length);
    entry.method = get(bytes, at + 10, 2);
    entry.crc = get(bytes, at + 16, 4);
    entry.size = get(bytes, at + 24, 4);
    const size_t data = local + 30 + get(bytes, local + 26, 2) + get(bytes, local + 28, 2);
    entry.data = bytes.substr(data, stored_size);
    entries.push_back(entry);
    at += 46 + skip;
  }
  return entries;
}

/// A stored zip of `entries` with correct CRCs and sizes: a well-formed file with any contents.
inline std::string write_stored_zip(const std::vector<ZipEntry>& entries) {
  using zip_detail::put;
  std::string out, central;
  for (const ZipEntry& e : entries) {
    const uint32_t crc =
        e.method != 0
            ? e.crc
            : static_cast<uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(e.data.data()),
                                            static_cast<uInt>(e.data.size())));
    const uint32_t size = e.method != 0 ? e.size : static_cast<uint32_t>(e.data.size());
    const auto offset = static_cast<uint32_t>(out.size());
    for (std::string* h : {&out, &central}) {
      const bool is_central = h == &central;
      put(*h, is_central ? 0x02014b50 : 0x04034b50, 4);
      if (is_central) put(*h, 20, 2);  // made by
      put(*h, 20, 2);                  // version needed
      put(*h, 0, 2);                   // flags
      put(*h, e.method, 2);
      put(*h, 0, 4);  // time, date
      put(*h, crc, 4);
      put(*h, static_cast<uint32_t>(e.data.size()), 4);
      put(*h, size, 4);
      put(*h, static_cast<uint32_t>(e.name.size()), 2);
      put(*h, 0, 2);  // extra
      if (is_central) {
        put(*h, 0, 2);  // comment
        put(*h, 0, 2);  // disk
        put(*h, 0, 2);  // internal attributes
        put(*h, 0, 4);  // external attributes
        put(*h, offset, 4);
      }
      *h += e.name;
      if (!is_central) *h += e.data;
    }
  }
  const auto central_offset = static_cast<uint32_t>(out.size());
  out += central;
  put(out, 0x06054b50, 4);
  put(out, 0, 4);  // disks
  put(out, static_cast<uint32_t>(entries.size()), 2);
  put(out, static_cast<uint32_t>(entries.size()), 2);
  put(out, static_cast<uint32_t>(central.size()), 4);
  put(out, central_offset, 4);
  put(out, 0, 2);  // comment
  return out;
}

}  // namespace ilpo::test
