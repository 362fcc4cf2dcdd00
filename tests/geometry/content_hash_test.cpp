// The content hash (geometry/content_hash.hpp) against XXH3-128 test vectors of the xxHash specification's sanity
// table (tests/sanity_test_vectors.h, XSUM_XXH128_testdata, seed 0), over its input: byte i is the top byte of
// PRIME32 * PRIME64^i (mod 2^64).
#include "geometry/content_hash.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace glab {
namespace {

std::string sanity_buffer(std::size_t n) {
  std::string out(n, '\0');
  std::uint64_t gen = 2654435761u;  // PRIME32
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<char>(gen >> 56);
    gen *= 11400714785074694797ull;  // PRIME64
  }
  return out;
}

struct Vector {
  std::size_t length;
  std::uint64_t low, high;
};

// One a length class of XXH3 (0, 1-3, 4-8, 9-16, 17-128, 129-240, longer with stripes and blocks).
const Vector kVectors[] = {
    {0, 0x6001C324468D497Full, 0x99AA06D3014798D8ull},    {1, 0xC44BDFF4074EECDBull, 0xA6CD5E9392000F6Aull},
    {6, 0x3E7039BDDA43CFC6ull, 0x082AFE0B8162D12Aull},    {12, 0x061A192713F69AD9ull, 0x6E3EFD8FC7802B18ull},
    {16, 0x562980258A998629ull, 0xC68C368ECF8A9C05ull},   {129, 0x86C9E3BC8F0A3B5Cull, 0x03815FC91F1B30B6ull},
    {241, 0xC5A639ECD2030E5Eull, 0x99A80ECF0ECFC647ull},  {4160, 0x4F323B15321E94E1ull, 0x67140711C1E3E335ull},
};

TEST(ContentHash, MatchesTheSpecificationsVectors) {
  const std::string buffer = sanity_buffer(4160);
  for (const Vector& v : kVectors) {
    const Hash128 h = xxh3_128(std::string_view(buffer).substr(0, v.length));
    EXPECT_EQ(h.low, v.low) << v.length;
    EXPECT_EQ(h.high, v.high) << v.length;
  }
}

TEST(ContentHash, TheKeyIsTheCanonicalHexHighHalfFirst) {
  EXPECT_EQ(content_hash(""), "99aa06d3014798d86001c324468d497f");
  EXPECT_EQ(content_hash("a").size(), 32u);
  EXPECT_NE(content_hash("a"), content_hash("b"));
}

TEST(ContentHash, StreamingInAnyPiecesEqualsTheWhole) {
  const std::string buffer = sanity_buffer(4160);
  for (std::size_t piece : {1u, 7u, 64u, 1000u}) {
    ContentHasher h;
    for (std::size_t at = 0; at < buffer.size(); at += piece)
      h.add(std::string_view(buffer).substr(at, piece));
    EXPECT_EQ(h.digest(), xxh3_128(buffer)) << piece;
  }
  EXPECT_EQ(ContentHasher().digest(), xxh3_128(""));
}

TEST(ContentHash, AMeshKeyChangesWithAnyCoordinateOrIndex) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  const Hash128 base = mesh_hash(m);
  TriangleMesh moved = m;
  moved.vertices[2].z() = 1e-300;
  EXPECT_NE(mesh_hash(moved), base);
  TriangleMesh flipped = m;
  flipped.faces[0] = {0, 2, 1};
  EXPECT_NE(mesh_hash(flipped), base);
  EXPECT_EQ(mesh_hash(TriangleMesh(m)), base);
}

}  // namespace
}  // namespace glab
