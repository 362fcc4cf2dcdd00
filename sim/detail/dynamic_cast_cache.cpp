#include "sim/detail/dynamic_cast_cache.hpp"

#include <cxxabi.h>
#include <dlfcn.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

using DynamicCast = void* (*)(const void*, const abi::__class_type_info*, const abi::__class_type_info*, std::ptrdiff_t);

struct Entry {
  const void* vtable;        // of the source subobject
  const void* dst_type;
  const void* src_type;
  const void* whole_vtable;  // of the whole object
  std::ptrdiff_t hint;
  std::ptrdiff_t offset;     // result - source, or kNull
};
constexpr std::ptrdiff_t kNull = PTRDIFF_MIN;
constexpr std::size_t kEntries = 512;  // direct mapped; a grasp's realizations use a few dozen keys
thread_local Entry cache[kEntries];
thread_local std::uint64_t hits = 0;

std::size_t slot(const void* vtable, const void* dst_type) {
  const auto v = reinterpret_cast<std::uintptr_t>(vtable), d = reinterpret_cast<std::uintptr_t>(dst_type);
  return ((v >> 3) ^ (d >> 3) * 7) % kEntries;
}

DynamicCast runtime_dynamic_cast() {
  static const DynamicCast runtime = [] {
    const auto f = reinterpret_cast<DynamicCast>(dlsym(RTLD_NEXT, "__dynamic_cast"));
    if (!f) {
      std::fprintf(stderr, "gripperlab: internal error: the C++ runtime's __dynamic_cast was not found\n");
      std::abort();
    }
    return f;
  }();
  return runtime;
}

// Out of line, so that a hit needs no stack frame.
[[gnu::noinline]] void* miss(const void* src, const abi::__class_type_info* src_type,
                             const abi::__class_type_info* dst_type, std::ptrdiff_t hint, const void* vtable,
                             const void* whole_vtable) {
  void* result = runtime_dynamic_cast()(src, src_type, dst_type, hint);
  if (std::strncmp(src_type->name(), "N5SimTK", 7) == 0)
    cache[slot(vtable, dst_type)] = {vtable, dst_type, src_type, whole_vtable, hint,
                                     result ? static_cast<const char*>(result) - static_cast<const char*>(src) : kNull};
  return result;
}

}  // namespace

// The Itanium C++ ABI's dynamic cast (libstdc++'s is found by `miss`): `src` is a polymorphic object of static type
// `src_type`; the result is its `dst_type` subobject, or null.
extern "C" void* __dynamic_cast(const void* src, const abi::__class_type_info* src_type,
                                const abi::__class_type_info* dst_type, std::ptrdiff_t hint) {
  if (!src) return nullptr;
  const void* vtable = *static_cast<const void* const*>(src);
  const std::ptrdiff_t to_whole = static_cast<const std::ptrdiff_t*>(vtable)[-2];  // the vtable's offset to top
  const void* whole_vtable = *reinterpret_cast<const void* const*>(static_cast<const char*>(src) + to_whole);
  const Entry& e = cache[slot(vtable, dst_type)];
  if (e.vtable == vtable && e.dst_type == dst_type && e.src_type == src_type && e.hint == hint &&
      e.whole_vtable == whole_vtable) {
    ++hits;
    return e.offset == kNull ? nullptr : const_cast<char*>(static_cast<const char*>(src)) + e.offset;
  }
  return miss(src, src_type, dst_type, hint, vtable, whole_vtable);
}

namespace glab {
std::uint64_t dynamic_cast_cache_hits() { return hits; }
}  // namespace glab
