// The one content hash of the project: XXH3-128 (xxHash, Debian's libxxhash), seed 0. It keys every cache: the
// results database's cells, evaluations and meshes, and the signed distance fields in memory. A key is the hash's
// canonical form, 32 hex digits with the high half first, so a key changes when any byte hashed changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "geometry/mesh.hpp"

namespace glab {

struct Hash128 {
  std::uint64_t low = 0, high = 0;
  std::string hex() const;  // canonical: high then low, 32 lower-case hex digits
  friend bool operator==(const Hash128&, const Hash128&) = default;
};

Hash128 xxh3_128(std::string_view bytes);

// Streaming: the hash of everything added, in order (the same as xxh3_128 of the concatenation).
class ContentHasher {
 public:
  ContentHasher();
  ~ContentHasher();
  ContentHasher(const ContentHasher&) = delete;
  ContentHasher& operator=(const ContentHasher&) = delete;
  ContentHasher& add(const void* data, std::size_t bytes);
  ContentHasher& add(std::string_view bytes) { return add(bytes.data(), bytes.size()); }
  Hash128 digest() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

std::string content_hash(std::string_view bytes);  // xxh3_128(bytes).hex()
// A mesh's key: its vertices' bytes, then its faces'.
Hash128 mesh_hash(const TriangleMesh& mesh);

}  // namespace glab
