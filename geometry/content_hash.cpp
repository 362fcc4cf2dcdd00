#include "geometry/content_hash.hpp"

#include <xxhash.h>

#include <cstdio>
#include <new>

#include "geometry/errors.hpp"

namespace glab {

std::string Hash128::hex() const {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(high),
                static_cast<unsigned long long>(low));
  return buf;
}

Hash128 xxh3_128(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return {h.low64, h.high64};
}

struct ContentHasher::State {
  XXH3_state_t* xxh = nullptr;
};

ContentHasher::ContentHasher() : state_(std::make_unique<State>()) {
  state_->xxh = XXH3_createState();
  if (!state_->xxh) throw std::bad_alloc();
  GLAB_ASSERT(XXH3_128bits_reset(state_->xxh) == XXH_OK);
}

ContentHasher::~ContentHasher() { XXH3_freeState(state_->xxh); }

ContentHasher& ContentHasher::add(const void* data, std::size_t bytes) {
  GLAB_ASSERT(XXH3_128bits_update(state_->xxh, data, bytes) == XXH_OK);
  return *this;
}

Hash128 ContentHasher::digest() const {
  const XXH128_hash_t h = XXH3_128bits_digest(state_->xxh);
  return {h.low64, h.high64};
}

std::string content_hash(std::string_view bytes) { return xxh3_128(bytes).hex(); }

Hash128 mesh_hash(const TriangleMesh& mesh) {
  ContentHasher h;
  h.add(mesh.vertices.data(), mesh.vertices.size() * sizeof(mesh.vertices[0]));
  h.add(mesh.faces.data(), mesh.faces.size() * sizeof(mesh.faces[0]));
  return h.digest();
}

}  // namespace glab
