// The pool's slots (study/stage_context.h): a waiter that is no longer
// wanted leaves without a slot once poked, so a finished search never waits
// for a slot to learn that it is done.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "obspace/study/stage_context.h"

namespace obspace {
namespace {

TEST(SlotsTest, ACancelledWaiterLeavesWithoutASlot) {
  Slots slots(1);
  SlotGuard held(slots, 0);  // the only slot, busy (a long training)
  std::atomic<bool> unwanted{false}, done{false}, got{true};
  std::thread waiter([&] {
    SlotGuard g(slots, 5, [&] { return unwanted.load(); });
    got = g.held();
    done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(done.load());  // waits while wanted
  unwanted = true;
  slots.Poke();
  waiter.join();  // without the cancel this would wait for `held` forever
  EXPECT_FALSE(got.load());
  // The slot is still the holder's, and free again after it.
  held.Release();
  SlotGuard next(slots, 0, [] { return false; });
  EXPECT_TRUE(next.held());
}

}  // namespace
}  // namespace obspace
