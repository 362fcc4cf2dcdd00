// Internal to sim: Simbody's 6x6 matrix inverse, SimTK::lapackInverse<6>, computed here without the LAPACK calls.
// Compiled as C++17 with the other Simbody users.
//
// Simbody inverts a 6x6 matrix per free body per step (the articulated-body inertia of its mobilizer, in forward
// dynamics) through the header template SimTK::lapackInverse, which calls LAPACK's dgetrf and dgetri. For a 6x6 the
// call overhead of reference LAPACK and BLAS (workspace queries, option-string checks, a recursion down to single
// columns) is most of the cost: 11,600 instructions an inverse, a tenth of a grasp's.
//
// This file defines that template's 6x6 double instance itself, with the same arithmetic in the same order as
// reference LAPACK 3.11 (dgetrf2's recursive LU with partial pivoting, then dgetri's unblocked inverse) and none of
// the overhead, so the inverse is the same to the bit. Simbody's library calls the instance through its symbol
// table, where the executable's definition comes first; the sim library asks the linker to include this file in every
// program that links sim (sim/CMakeLists.txt). A test checks both: the bits against LAPACK's own, and that Simbody's
// forward dynamics reaches this definition.
#pragma once

#include <SimTKcommon.h>

#include <cstdint>

namespace SimTK {
template <>
Mat<6, 6, double, 6, 1>::TInvert lapackInverse<6, double, 6, 1>(const Mat<6, 6, double, 6, 1>& m);
}  // namespace SimTK

namespace glab {
// How many 6x6 inverses this thread has taken through the definition above (for the test that checks that Simbody
// reaches it).
std::uint64_t small_inverse_calls();
}  // namespace glab
