#pragma once
/// \file
/// Counting of heap allocations for the no-allocation tests (house habit: stepping never
/// allocates). allocation_counter.cpp replaces the global operator new once for the whole test
/// executable; these functions switch the counting on and off.

namespace pantosim::test::allocations {

/// Reset the count to zero and count every operator new from now on.
void start();
/// Stop counting (the count is kept).
void stop();
/// Allocations counted between the last start() and stop() (or now, if still counting).
long count();

}  // namespace pantosim::test::allocations
