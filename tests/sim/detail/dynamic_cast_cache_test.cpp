// sim/detail/dynamic_cast_cache.cpp: the cached dynamic casts must be the language's, and Simbody must reach them.
#include "sim/detail/dynamic_cast_cache.hpp"

#include <gtest/gtest.h>

#include <Simbody.h>

#include <typeinfo>

// In namespace SimTK, so that the cache serves these types (it serves Simbody's only).
namespace SimTK {
namespace dynamic_cast_cache_test {

struct Base {
  virtual ~Base() = default;
  int base = 0;
};
struct Left;
struct Both;
Both* seen_while_constructing = nullptr;
// Virtual inheritance: the Base subobject's place, and so every cast's offset, depends on the whole object's type.
struct Left : virtual Base {
  Left();
  int left = 1;
};
struct Right : virtual Base {
  int right = 2;
};
struct Both : Left, Right {
  int both = 3;
};
struct Other : Base {  // a second, non-virtual path to a Base
  int other = 4;
};
struct Unrelated {
  virtual ~Unrelated() = default;
};
struct Pair : Other, Unrelated {};
struct Other2 : Base {
  int other2 = 5;
};
// Two Base subobjects in one object: the same whole object, the same types, a different source subobject.
struct Twice : Other, Other2 {};
// While a Both is being built, its Left part is not yet a Both: the cast must fail, whatever was cached before.
Left::Left() { seen_while_constructing = dynamic_cast<Both*>(static_cast<Base*>(this)); }

}  // namespace dynamic_cast_cache_test
}  // namespace SimTK

namespace glab {
namespace {

using namespace SimTK::dynamic_cast_cache_test;

// Each expectation is what the language defines, written with static casts from the complete objects.
TEST(DynamicCastCache, AnswersAreTheLanguagesOnRepeatsAcrossDynamicTypes) {
  Both both;
  Left left;
  Other other;
  Pair pair;
  Twice twice;
  const std::uint64_t before = dynamic_cast_cache_hits();
  for (int repeat = 0; repeat < 3; ++repeat) {  // the first pass fills the cache, the others read it
    Base* b_both = &both;
    Base* b_left = &left;
    Base* b_other = &other;
    Base* b_pair = static_cast<Other*>(&pair);
    // One static type, several dynamic types: the same (source, target) types give different answers.
    EXPECT_EQ(dynamic_cast<Right*>(b_both), static_cast<Right*>(&both));
    EXPECT_EQ(dynamic_cast<Right*>(b_left), nullptr);
    EXPECT_EQ(dynamic_cast<Right*>(b_other), nullptr);
    EXPECT_EQ(dynamic_cast<Left*>(b_both), static_cast<Left*>(&both));
    EXPECT_EQ(dynamic_cast<Left*>(b_left), &left);
    EXPECT_EQ(dynamic_cast<Both*>(b_both), &both);
    EXPECT_EQ(dynamic_cast<Both*>(b_left), nullptr);
    EXPECT_EQ(dynamic_cast<Other*>(b_pair), static_cast<Other*>(&pair));
    // A cross cast, to a sibling base at another offset, and back.
    Right* r = static_cast<Right*>(&both);
    EXPECT_EQ(dynamic_cast<Left*>(r), static_cast<Left*>(&both));
    Unrelated* u = dynamic_cast<Unrelated*>(static_cast<Other*>(&pair));
    EXPECT_EQ(u, static_cast<Unrelated*>(&pair));
    EXPECT_EQ(dynamic_cast<Other*>(u), static_cast<Other*>(&pair));
    EXPECT_EQ(dynamic_cast<Unrelated*>(b_other), nullptr);
    Base* b_twice_1 = static_cast<Other*>(&twice);
    Base* b_twice_2 = static_cast<Other2*>(&twice);
    EXPECT_EQ(dynamic_cast<Other*>(b_twice_1), static_cast<Other*>(&twice));  // a downcast
    EXPECT_EQ(dynamic_cast<Other*>(b_twice_2), static_cast<Other*>(&twice));  // a cross cast, from another offset
    EXPECT_EQ(dynamic_cast<Twice*>(b_twice_2), &twice);
    // A failed reference cast still throws.
    EXPECT_THROW((void)dynamic_cast<Right&>(*b_left), std::bad_cast);
    EXPECT_EQ(dynamic_cast<Right&>(*b_both).right, 2);
  }
  EXPECT_GT(dynamic_cast_cache_hits(), before);
}

TEST(DynamicCastCache, AnObjectUnderConstructionIsNotItsFinalType) {
  {
    Both warm;  // a finished Both: its casts are cached
    Base* b = &warm;
    EXPECT_EQ(dynamic_cast<Both*>(b), &warm);
    EXPECT_EQ(dynamic_cast<Both*>(b), &warm);
  }
  for (int repeat = 0; repeat < 2; ++repeat) {
    seen_while_constructing = reinterpret_cast<Both*>(1);
    Both built;
    EXPECT_EQ(seen_while_constructing, nullptr);
    Base* b = &built;
    EXPECT_EQ(dynamic_cast<Both*>(b), &built);
  }
}

// Simbody's realizations reach the cache (its downcasts of cache entries are dynamic casts in Debian's build).
TEST(DynamicCastCache, SimbodyRealizationsAreServed) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1)));
  SimTK::MobilizedBody::Free free(matter.Ground(), body);
  SimTK::State state = system.realizeTopology();
  system.realize(state, SimTK::Stage::Acceleration);
  const std::uint64_t before = dynamic_cast_cache_hits();
  // Through the library (State's inline setters, compiled here with NDEBUG, would not match its build).
  free.setQToFitTranslation(state, SimTK::Vec3(0.1, 0, 0));
  system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_GT(dynamic_cast_cache_hits(), before + 10);
}

// Types outside SimTK always go to the runtime: their answers are right and never come from the cache.
struct Animal {
  virtual ~Animal() = default;
};
struct Cat : Animal {};
struct Dog : Animal {};

TEST(DynamicCastCache, OtherTypesAreNotCached) {
  Cat cat;
  Dog dog;
  Animal* a[2] = {&cat, &dog};
  const std::uint64_t before = dynamic_cast_cache_hits();
  for (int repeat = 0; repeat < 3; ++repeat) {
    EXPECT_EQ(dynamic_cast<Cat*>(a[0]), &cat);
    EXPECT_EQ(dynamic_cast<Cat*>(a[1]), nullptr);
    EXPECT_EQ(dynamic_cast<Dog*>(a[1]), &dog);
  }
  EXPECT_EQ(dynamic_cast_cache_hits(), before);
}

}  // namespace
}  // namespace glab
