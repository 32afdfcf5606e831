// A pressing peg's physics step allocates nothing once the contact is made: on the ring's top (the face
// patch, reduced to its moments: lib/sim/src/flat_face_patch.cpp) and in the hole (on the table), so the
// batch's millions of steps do not touch the heap.
#include <catch2/catch.hpp>

#include "bench/peg_press.hpp"
#include "sim_test_support.hpp"
#include "support/counting_new.hpp"  // the one file of test_sim that includes it

TEST_CASE("a pressing peg's step does not allocate, landed or inserted", "[sim][flat_face]") {
  for (const double offset_m : {0.003, 0.0005}) {
    sim::World world(sim_test::pegRing(), 1);
    bench::guardedPress(world, offset_m, 6.0, 200);
    const long before = test_support::allocationCount();
    for (int i = 0; i < 500; ++i) world.step();
    const long allocations = test_support::allocationCount() - before;  // before INFO, which allocates
    INFO("offset " << offset_m * 1e3 << " mm");
    CHECK(allocations == 0);
    CHECK(world.sensorWrench()(2) > 3.0);  // still pressing
  }
}
