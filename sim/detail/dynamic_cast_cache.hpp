// Internal to sim: a per-thread cache of the C++ runtime's dynamic casts from Simbody's types.
//
// Debian 12 builds Simbody without NDEBUG, so its SimTK_DYNAMIC_CAST_DEBUG (every Value<T>::downcast of a cache
// entry, every Subsystem and System getRep()) is a dynamic_cast, not a static_cast: its realizations fill their state
// digests through ~2.7 million casts over 10 rotorcap grasps, 8 % of a grasp's instructions (__dynamic_cast walking
// the type graph, ~90 instructions a cast).
//
// This file defines __dynamic_cast (the Itanium C++ ABI's entry point) in the executable, which comes first in the
// dynamic symbol lookup, as the 6x6 inverse of small_inverse.hpp does. It remembers the runtime's answer per source
// subobject vtable, whole-object vtable, source type, target type and hint, and answers repeats from the cache. The
// runtime's answer is a function of exactly these: it reads the source's vtable (its offset to the whole object and
// the whole object's type), the whole object's vtable (a check made while the object is being constructed), and the
// immutable type graph; the result is at a fixed offset from the source. So a cached answer is the runtime's own.
// Only casts whose source type is in namespace SimTK are cached (Simbody's library is never unloaded, so its
// vtables and type descriptors never change address); others go to the runtime each time. Misses go to the
// runtime's __dynamic_cast, found with dlsym(RTLD_NEXT). A test checks the answers on a hierarchy with virtual and
// multiple inheritance and during construction, and that Simbody's realizations reach the cache.
#pragma once

#include <cstdint>

namespace glab {
// How many casts this thread has had answered from the cache.
std::uint64_t dynamic_cast_cache_hits();
}  // namespace glab
