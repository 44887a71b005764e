// The time-step loop must not allocate (house habit 1): count operator new during step().

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pantosim/simulation/simulate.hpp"
#include "support/thesis_specs.hpp"

// GCC pairs the inlined replacement new with free() and warns; the pairing is the intended one.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// Replace the global allocation functions (the standard allows it) with counting ones.
void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace pantosim {
namespace {

TEST(NoAllocation, SteppingTwoPantographsWithSnapshotsAllocatesNothing) {
  const CatenaryModel model = build_catenary(test::thesis_baseline());
  const ModalBasis modes = compute_modes(model);
  PantographSpec trailing = thesis_prototype_2();
  trailing.offset = 60.0;
  const auto pantographs = make_pantographs({thesis_prototype_1(), trailing});
  RunConfig run;
  run.speed = 250 / 3.6;  // with loss of contact, so every branch runs
  run.snapshot_interval = 0.1;
  run.output_interval = 2e-3;
  SimulationData data = prepare_simulation(model, modes, pantographs, run);
  allocations = 0;
  counting = true;
  while (!data.done()) step(modes, pantographs, data);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_GT(data.result.snapshots.size(), 30u);
}

}  // namespace
}  // namespace pantosim
