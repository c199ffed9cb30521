#include "core/pipeline/result_cache.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>
#include <thread>

#include <unistd.h>

#include "core/error.h"
#include "core/pipeline/submesh_hash.h"

namespace dcquad {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'D', 'C', 'Q', 'C', 'A', 'C', 'H', '1'};
constexpr const char* kSuffix = ".entry";
constexpr std::size_t kDigestChars = 32;
constexpr char kPartitionMagic[8] = {'D', 'C', 'Q', 'P', 'A', 'R', 'T', '1'};
constexpr const char* kPartitionSuffix = ".partition";

bool valid_key(const std::string& key) {
  return key.size() == 32 &&
         std::all_of(key.begin(), key.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

class Writer {
 public:
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void str(const std::string& s) {
    u64(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void vec3(const Vec3& p) {
    for (int k = 0; k < 3; ++k) f64(p[k]);
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// Bounds-checked reads: any overrun or absurd count sets failed() and returns zeros.
class Reader {
 public:
  Reader(const char* data, std::size_t size) : data_(data), size_(size) {}
  std::uint64_t u64() {
    if (size_ - pos_ < 8) return fail();
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<unsigned char>(data_[pos_ + i])} << (8 * i);
    pos_ += 8;
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    if (failed_ || n > size_ - pos_) return fail(), std::string();
    std::string s(data_ + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  Vec3 vec3() {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = f64();
    return p;
  }
  // A count of items of at least `item_bytes` bytes each that the rest of the data can hold.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = u64();
    if (failed_ || n > (size_ - pos_) / std::max<std::size_t>(1, item_bytes)) return fail(), 0;
    return static_cast<std::size_t>(n);
  }
  bool failed() const { return failed_; }
  bool at_end() const { return pos_ == size_; }

 private:
  std::uint64_t fail() {
    failed_ = true;
    pos_ = size_;
    return 0;
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

void check_entry(const CacheEntry& e) {
  auto bad = [](const std::string& what) { throw Error(ErrorKind::kInvalidInput, "result cache: " + what); };
  if (e.refs.size() != e.points.size()) bad("one ref per point expected");
  for (const auto& r : e.refs) {
    if (r.curve < -1 || r.curve >= static_cast<std::int32_t>(e.curves.size())) bad("ref names an unknown curve");
    if (r.curve >= 0 && (r.index < 0 || r.index > e.curves[static_cast<std::size_t>(r.curve)].kappa))
      bad("ref index outside its curve");
  }
  for (const auto& q : e.quads)
    for (auto v : q)
      if (v >= e.points.size()) bad("quad names an unknown point");
  for (const auto& c : e.curves)
    if (c.kappa < 1 || c.points.size() != static_cast<std::size_t>(c.kappa) + 1) bad("curve needs kappa + 1 points");
}

std::string encode_payload(const std::string& key, const CacheEntry& e) {
  Writer w;
  w.str(key);
  w.u64(e.points.size());
  for (std::size_t i = 0; i < e.points.size(); ++i) {
    w.vec3(e.points[i]);
    w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(e.refs[i].curve)));
    w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(e.refs[i].index)));
  }
  w.u64(e.quads.size());
  for (const auto& q : e.quads)
    for (auto v : q) w.u64(v);
  w.u64(e.curves.size());
  for (const auto& c : e.curves) {
    w.str(c.identity);
    w.u64(static_cast<std::uint64_t>(c.kappa));
    for (const auto& p : c.points) w.vec3(p);
  }
  w.str(e.method);
  w.str(e.placement);
  return std::move(w.bytes());
}

std::string digest_of(const std::string& payload) {
  Hasher h;
  h.add(std::string("cache-entry-v1"));
  h.add(payload);
  return h.hex();
}

std::optional<CacheEntry> decode_payload(const std::string& payload, const std::string& key) {
  Reader r(payload.data(), payload.size());
  if (r.str() != key || r.failed()) return std::nullopt;
  CacheEntry e;
  const std::size_t np = r.count(40);
  e.points.resize(np);
  e.refs.resize(np);
  for (std::size_t i = 0; i < np; ++i) {
    e.points[i] = r.vec3();
    e.refs[i].curve = static_cast<std::int32_t>(static_cast<std::int64_t>(r.u64()));
    e.refs[i].index = static_cast<std::int32_t>(static_cast<std::int64_t>(r.u64()));
  }
  const std::size_t nq = r.count(32);
  e.quads.resize(nq);
  for (auto& q : e.quads)
    for (auto& v : q) {
      const std::uint64_t x = r.u64();
      v = x < np ? static_cast<std::uint32_t>(x) : std::uint32_t(-1);
    }
  const std::size_t nc = r.count(16);
  e.curves.resize(nc);
  for (auto& c : e.curves) {
    c.identity = r.str();
    const std::uint64_t kappa = r.u64();
    if (r.failed() || kappa < 1 || kappa > payload.size()) return std::nullopt;
    c.kappa = static_cast<int>(kappa);
    for (std::uint64_t k = 0; k <= kappa && !r.failed(); ++k) c.points.push_back(r.vec3());
  }
  e.method = r.str();
  e.placement = r.str();
  if (r.failed() || !r.at_end()) return std::nullopt;
  try {
    check_entry(e);
  } catch (const Error&) {
    return std::nullopt;
  }
  return e;
}

std::string encode_partition(const FacePartitionRecord& record) {
  if (record.keys.size() != record.labels.size())
    throw Error(ErrorKind::kInvalidInput, "result cache: a partition record needs one label per key");
  Writer w;
  w.str(record.options);
  w.u64(record.keys.size());
  for (std::size_t i = 0; i < record.keys.size(); ++i) {
    w.u64(record.keys[i]);
    w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(record.labels[i])));
  }
  return std::move(w.bytes());
}

std::string partition_digest_of(const std::string& payload) {
  Hasher h;
  h.add(std::string("partition-v1"));
  h.add(payload);
  return h.hex();
}

std::optional<FacePartitionRecord> decode_partition(const std::string& payload) {
  Reader r(payload.data(), payload.size());
  FacePartitionRecord record;
  record.options = r.str();
  const std::size_t n = r.count(16);
  record.keys.resize(n);
  record.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    record.keys[i] = r.u64();
    const auto label = static_cast<std::int64_t>(r.u64());
    if (label < 0 || label > std::numeric_limits<std::int32_t>::max() ||
        (i > 0 && record.keys[i] <= record.keys[i - 1]))
      return std::nullopt;
    record.labels[i] = static_cast<std::int32_t>(label);
  }
  if (r.failed() || !r.at_end()) return std::nullopt;
  return record;
}

// Writes magic, payload size, payload and trailer (a digest) to a temporary file next to `path`
// (named after `key`, the process, the thread and `serial`), then renames it onto `path`, so that a
// reader sees the old file or the whole new one. False (nothing left behind) on any failure.
bool write_atomically(const fs::path& path, const std::string& key, const char (&magic)[8], const std::string& payload,
                      const std::string& trailer, std::size_t serial) {
  Writer header;
  header.u64(payload.size());
  const fs::path temp = path.parent_path() / (key + ".tmp." + std::to_string(::getpid()) + "." +
                                              std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id())) +
                                              "." + std::to_string(serial));
  std::error_code ec;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(magic, sizeof magic);
    out.write(header.bytes().data(), static_cast<std::streamsize>(header.bytes().size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.write(trailer.data(), static_cast<std::streamsize>(trailer.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return false;
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    return false;
  }
  return true;
}

}  // namespace

std::string partition_record_digest(const FacePartitionRecord& record) {
  return partition_digest_of(encode_partition(record));
}

std::optional<std::string> ResultCache::put_partition(const FacePartitionRecord& record) {
  const std::string payload = encode_partition(record);
  const std::string key = partition_digest_of(payload);
  if (!write_atomically(options_.directory / (key + kPartitionSuffix), key, kPartitionMagic, payload, key,
                        temp_counter_++))
    return std::nullopt;
  ++writes_;
  return key;
}

std::optional<FacePartitionRecord> ResultCache::get_partition(const std::string& key) {
  if (!valid_key(key)) throw Error(ErrorKind::kInvalidInput, "result cache: bad key '" + key + "'");
  const fs::path path = options_.directory / (key + kPartitionSuffix);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ++misses_;
    return std::nullopt;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto damaged = [&]() -> std::optional<FacePartitionRecord> {
    ++damaged_;
    ++misses_;
    return std::nullopt;
  };
  if (bytes.size() < sizeof kPartitionMagic + 8 + kDigestChars ||
      std::memcmp(bytes.data(), kPartitionMagic, sizeof kPartitionMagic) != 0)
    return damaged();
  Reader header(bytes.data() + sizeof kPartitionMagic, 8);
  const std::uint64_t payload_size = header.u64();
  if (payload_size != bytes.size() - sizeof kPartitionMagic - 8 - kDigestChars) return damaged();
  const std::string payload = bytes.substr(sizeof kPartitionMagic + 8, static_cast<std::size_t>(payload_size));
  // The stored digest is the key: a record renamed to another key, or altered, is refused.
  if (bytes.substr(bytes.size() - kDigestChars) != key || partition_digest_of(payload) != key) return damaged();
  std::optional<FacePartitionRecord> record = decode_partition(payload);
  if (!record) return damaged();
  std::error_code ec;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // least recently used order
  ++hits_;
  return record;
}

std::string cache_entry_digest(const std::string& key, const CacheEntry& entry) {
  check_entry(entry);
  return digest_of(encode_payload(key, entry));
}

ResultCache::ResultCache(ResultCacheOptions options) : options_(std::move(options)) {
  std::error_code ec;
  fs::create_directories(options_.directory, ec);
  if (ec || !fs::is_directory(options_.directory))
    throw Error(ErrorKind::kIo, "result cache: cannot create " + options_.directory.string() +
                                    (ec ? ": " + ec.message() : std::string()));
}

fs::path ResultCache::path_of(const std::string& key) const {
  if (!valid_key(key)) throw Error(ErrorKind::kInvalidInput, "result cache: bad key '" + key + "'");
  return options_.directory / (key + kSuffix);
}

std::optional<ResultCache::Hit> ResultCache::get(const std::string& key) {
  const fs::path path = path_of(key);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ++misses_;
    return std::nullopt;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto damaged = [&]() -> std::optional<Hit> {
    ++damaged_;
    ++misses_;
    return std::nullopt;
  };
  if (bytes.size() < sizeof kMagic + 8 + kDigestChars || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return damaged();
  Reader header(bytes.data() + sizeof kMagic, 8);
  const std::uint64_t payload_size = header.u64();
  if (payload_size != bytes.size() - sizeof kMagic - 8 - kDigestChars) return damaged();
  std::string payload = bytes.substr(sizeof kMagic + 8, static_cast<std::size_t>(payload_size));
  const std::string stored = bytes.substr(bytes.size() - kDigestChars);
  const std::string digest = digest_of(payload);
  if (stored != digest) return damaged();
  std::optional<CacheEntry> entry = decode_payload(payload, key);
  if (!entry) return damaged();
  std::error_code ec;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // least recently used order
  ++hits_;
  return Hit{std::move(*entry), digest};
}

std::optional<std::string> ResultCache::put(const std::string& key, const CacheEntry& entry) {
  check_entry(entry);
  const std::string payload = encode_payload(key, entry);
  const std::string digest = digest_of(payload);
  if (!write_atomically(path_of(key), key, kMagic, payload, digest, temp_counter_++)) return std::nullopt;
  ++writes_;
  return digest;
}

void ResultCache::trim() {
  struct File {
    fs::file_time_type time;
    std::string name;
    std::uintmax_t size;
  };
  std::vector<File> files;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(options_.directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp.") != std::string::npos) {  // a writer that died before its rename
      std::error_code e;
      const auto time = fs::last_write_time(it->path(), e);
      if (!e && time < fs::file_time_type::clock::now() - std::chrono::hours(1)) fs::remove(it->path(), e);
      continue;
    }
    const auto ends_with = [&name](const std::string& suffix) {
      return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (!ends_with(kSuffix) && !ends_with(kPartitionSuffix)) continue;
    std::error_code e1, e2;
    const auto size = fs::file_size(it->path(), e1);
    const auto time = fs::last_write_time(it->path(), e2);
    if (e1 || e2) continue;
    files.push_back({time, name, size});
    total += size;
  }
  if (total <= options_.max_bytes) return;
  std::sort(files.begin(), files.end(),
            [](const File& a, const File& b) { return a.time != b.time ? a.time < b.time : a.name < b.name; });
  for (const auto& f : files) {
    if (total <= options_.max_bytes) break;
    std::error_code e;
    if (fs::remove(options_.directory / f.name, e)) ++evicted_;
    total -= f.size;
  }
}

ResultCacheStats ResultCache::stats() const {
  return {hits_.load(), misses_.load(), damaged_.load(), writes_.load(), evicted_.load()};
}

}  // namespace dcquad
