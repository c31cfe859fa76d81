#include "ilpo/checkpoint/zip_integrity.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

#include "base/input_error.h"

namespace ilpo::checkpoint {
namespace {

constexpr uint32_t kEndOfCentralDirectory = 0x06054b50;
constexpr uint32_t kZip64EndOfCentralDirectory = 0x06064b50;
constexpr uint32_t kZip64Locator = 0x07064b50;
constexpr uint32_t kCentralHeader = 0x02014b50;
constexpr uint32_t kLocalHeader = 0x04034b50;
constexpr uint64_t kSaturated32 = 0xffffffffu;

/// Little-endian fields of `bytes`, every read bounds-checked.
class Fields {
 public:
  Fields(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  uint64_t get(uint64_t at, int width) const {
    if (at > bytes_.size() || bytes_.size() - at < static_cast<uint64_t>(width))
      fail("a zip header points past the end of the file");
    uint64_t v = 0;
    for (int i = width - 1; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(bytes_[at + i]);
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ": damaged checkpoint: " + what);
  }
  uint64_t size() const { return bytes_.size(); }

 private:
  const std::string& bytes_;
  const std::string& path_;
};

uint32_t crc_of_stored(const std::string& bytes, uint64_t at, uint64_t size) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data() + at);
  for (uint64_t done = 0; done < size;) {
    const auto piece = static_cast<uInt>(std::min<uint64_t>(size - done, 1u << 30));
    crc = ::crc32(crc, data + done, piece);
    done += piece;
  }
  return static_cast<uint32_t>(crc);
}

/// Inflates a raw deflate stream, checking that it ends exactly at `stored` bytes and yields
/// `size` bytes; returns their CRC-32.
uint32_t crc_of_deflated(const std::string& bytes, uint64_t at, uint64_t stored, uint64_t size,
                         const Fields& f, const std::string& name) {
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) f.fail("cannot inflate '" + name + "'");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + at));
  z.avail_in = static_cast<uInt>(std::min<uint64_t>(stored, std::numeric_limits<uInt>::max()));
  uLong crc = ::crc32(0L, Z_NULL, 0);
  uint64_t produced = 0;
  unsigned char out[16384];
  int status = Z_OK;
  while (status == Z_OK) {
    z.next_out = out;
    z.avail_out = sizeof out;
    status = inflate(&z, Z_NO_FLUSH);
    const auto n = static_cast<uInt>(sizeof out - z.avail_out);
    crc = ::crc32(crc, out, n);
    produced += n;
    if (produced > size) break;
    if (status == Z_BUF_ERROR && z.avail_in == 0) break;  // the stream stops short
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END || produced != size || z.avail_in != 0)
    f.fail("'" + name + "' does not inflate to its " + std::to_string(size) + " bytes");
  return static_cast<uint32_t>(crc);
}

}  // namespace

std::vector<ZipRecord> check_zip_integrity(const std::string& bytes, const std::string& path) {
  const Fields f(bytes, path);
  if (bytes.size() < 22) f.fail("too short to be a zip file");
  // The end-of-central-directory record: the last signature within its maximal comment length.
  uint64_t end = bytes.size() - 22;
  const uint64_t lowest = bytes.size() > 22 + 0xffff ? bytes.size() - 22 - 0xffff : 0;
  while (f.get(end, 4) != kEndOfCentralDirectory) {
    if (end == lowest) f.fail("no zip end-of-central-directory record (the file was cut short?)");
    --end;
  }
  if (f.get(end + 4, 2) != 0 || f.get(end + 6, 2) != 0) f.fail("a multi-disk zip file");
  uint64_t count = f.get(end + 10, 2);
  uint64_t directory_size = f.get(end + 12, 4);
  uint64_t directory = f.get(end + 16, 4);
  if (f.get(end + 8, 2) != count) f.fail("the zip's entry counts disagree");
  // LibTorch writes a zip64 end record and its locator before the classic one; when present,
  // they must agree with it (or carry the values the classic record saturates).
  if (end >= 20 && f.get(end - 20, 4) == kZip64Locator) {
    const uint64_t at = f.get(end - 20 + 8, 8);
    if (f.get(at, 4) != kZip64EndOfCentralDirectory) f.fail("a damaged zip64 end record");
    const uint64_t count64 = f.get(at + 32, 8), size64 = f.get(at + 40, 8);
    const uint64_t directory64 = f.get(at + 48, 8);
    auto agree = [](uint64_t classic, uint64_t wide, uint64_t saturated) {
      return classic == wide || classic == saturated;
    };
    if (!agree(count, count64, 0xffff) || !agree(directory_size, size64, kSaturated32) ||
        !agree(directory, directory64, kSaturated32) || f.get(at + 24, 8) != count64)
      f.fail("the zip's two end records disagree");
    count = count64;
    directory_size = size64;
    directory = directory64;
  }
  if (directory > end || directory_size > end - directory)
    f.fail("the zip's central directory lies outside the file");

  std::vector<ZipRecord> records;
  uint64_t at = directory;
  for (uint64_t i = 0; i < count; ++i) {
    if (f.get(at, 4) != kCentralHeader) f.fail("a damaged zip central directory");
    const uint64_t method = f.get(at + 10, 2);
    const uint64_t crc = f.get(at + 16, 4);
    uint64_t stored = f.get(at + 20, 4), size = f.get(at + 24, 4);
    const uint64_t name_length = f.get(at + 28, 2), extra_length = f.get(at + 30, 2);
    const uint64_t comment_length = f.get(at + 32, 2);
    uint64_t local = f.get(at + 42, 4);
    if (at + 46 + name_length + extra_length + comment_length > directory + directory_size)
      f.fail("a zip central entry runs past the directory");
    ZipRecord record;
    record.name = bytes.substr(at + 46, name_length);
    // Zip64 extra field (id 1): the saturated 32-bit values, in order size, stored, offset.
    for (uint64_t x = at + 46 + name_length; x + 4 <= at + 46 + name_length + extra_length;) {
      const uint64_t id = f.get(x, 2), length = f.get(x + 2, 2);
      if (id == 1) {
        uint64_t p = x + 4;
        if (size == kSaturated32) size = f.get(p, 8), p += 8;
        if (stored == kSaturated32) stored = f.get(p, 8), p += 8;
        if (local == kSaturated32) local = f.get(p, 8);
      }
      x += 4 + length;
    }
    if ((f.get(at + 8, 2) & 1) != 0) f.fail("'" + record.name + "' is encrypted");
    if (method != 0 && method != 8)
      f.fail("'" + record.name + "' uses zip compression method " + std::to_string(method));
    if (method == 0 && stored != size) f.fail("'" + record.name + "' has two sizes");
    // The local header must repeat the name; the data follows it and must end before the
    // central directory.
    if (f.get(local, 4) != kLocalHeader) f.fail("'" + record.name + "' has no local header");
    const uint64_t local_name = f.get(local + 26, 2), local_extra = f.get(local + 28, 2);
    const uint64_t data = local + 30 + local_name + local_extra;
    if (local_name != name_length || bytes.compare(local + 30, name_length, record.name) != 0)
      f.fail("'" + record.name + "' has a damaged local header");
    if (data > directory || stored > directory - data)
      f.fail("'" + record.name + "' runs past the end of the zip's data");
    const uint32_t actual = method == 0
                                ? crc_of_stored(bytes, data, stored)
                                : crc_of_deflated(bytes, data, stored, size, f, record.name);
    if (actual != crc) f.fail("'" + record.name + "' does not match its CRC-32");
    record.size = size;
    records.push_back(record);
    at += 46 + name_length + extra_length + comment_length;
  }
  return records;
}

}  // namespace ilpo::checkpoint
