#pragma once
// The result cache of incremental re-meshing (issue 13): one file per submesh result, keyed by
// the submesh's identity (core/pipeline/submesh_hash.h), on disk, bounded in size (least recently
// used entries are removed first).
//
// An entry holds what remesh() needs to put an unchanged submesh back without quadrangulating it
// again: its final (smoothed) quads, its boundary points expressed relative to its boundary curves
// (curve identity and index along the curve), not by global ids, which change between runs, and
// each curve's count kappa with its output points.
//
// Robustness: every write goes to a unique temporary name and is renamed into place (readers see
// a whole entry or none); every entry carries its key and a checksum of its bytes, so a damaged,
// truncated or foreign file is a miss (counted in stats().damaged), never served, never a crash.
// Thread-safety: one ResultCache may be used from several threads and several processes may
// share a directory (rename is atomic; a concurrent eviction only turns a hit into a miss).

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/indexed_mesh.h"
#include "segmentation/incremental_segmentation.h"

namespace dcquad {

// A boundary curve of the cached submesh.
struct CachedCurve {
  std::string identity;      // hash_curve() id
  int kappa = 0;             // its quad-edge count
  std::vector<Vec3> points;  // kappa + 1 output points along it, in its canonical direction
};

// Where a point of the cached submesh lies: on curve `curve` (an index into CacheEntry::curves)
// at `index` (0..kappa, canonical direction), or curve -1 for a point of this submesh only.
struct CachedPointRef {
  std::int32_t curve = -1;
  std::int32_t index = 0;
};

struct CacheEntry {
  std::vector<Vec3> points;                         // the submesh's output points
  std::vector<CachedPointRef> refs;                 // #points
  std::vector<std::array<std::uint32_t, 4>> quads;  // over `points`, oriented as the output
  std::vector<CachedCurve> curves;                  // its boundary curves
  std::string method, placement;                    // as the report gave them
};

struct ResultCacheOptions {
  std::filesystem::path directory;                 // created if missing
  std::uint64_t max_bytes = std::uint64_t{1} << 30;  // trim() keeps the entries' total below this (bytes)
};

struct ResultCacheStats {
  std::size_t hits = 0, misses = 0, damaged = 0, writes = 0, evicted = 0;
};

class ResultCache {
 public:
  // \throw Error(kIo) if the directory cannot be created.
  explicit ResultCache(ResultCacheOptions options);

  // The entry stored under `key` and its digest (a checksum of its bytes, what put() returned
  // when it was written), or nullopt when it is missing or damaged. Marks the entry as used.
  // \throw Error(kInvalidInput) if the key is not 32 lower-case hex digits.
  struct Hit {
    CacheEntry entry;
    std::string digest;
  };
  std::optional<Hit> get(const std::string& key);

  // Stores `entry` under `key` (replacing any); returns its digest, or nullopt if the file system
  // refused (the cache is an optimisation: a failed write is not an error of the run).
  // \throw Error(kInvalidInput) for a bad key or an entry whose refs/quads do not index its points/curves.
  std::optional<std::string> put(const std::string& key, const CacheEntry& entry);

  // A run's face partition (segmentation/incremental_segmentation.h), for the next incremental
  // run's segmentation: stored in its own file (`<key>.partition`, checksummed and renamed into
  // place as entries are, trimmed with them). The key is the record's digest
  // (partition_record_digest), so get_partition returns the very record that was put, or nullopt
  // when it is missing, damaged or another one. put_partition returns the key, or nullopt if the
  // file system refused. \throw Error(kInvalidInput) for a bad key, or a record whose sizes differ.
  std::optional<std::string> put_partition(const FacePartitionRecord& record);
  std::optional<FacePartitionRecord> get_partition(const std::string& key);

  // Removes least recently used entries until the total is at most max_bytes, and temporary
  // files older than an hour (writers that died before renaming).
  void trim();

  const std::filesystem::path& directory() const { return options_.directory; }
  ResultCacheStats stats() const;

 private:
  std::filesystem::path path_of(const std::string& key) const;
  ResultCacheOptions options_;
  std::atomic<std::size_t> hits_{0}, misses_{0}, damaged_{0}, writes_{0}, evicted_{0}, temp_counter_{0};
};

// The digest put() would return for this entry under this key (tests, and the report).
std::string cache_entry_digest(const std::string& key, const CacheEntry& entry);

// The key put_partition() stores this record under (32 hex digits).
std::string partition_record_digest(const FacePartitionRecord& record);

}  // namespace dcquad
