// A task thread runs its tasks in order on one thread, gives their results and errors through
// their futures, and finishes what is queued before it goes.

#include "stereotrack/util/task_thread.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace stereotrack {
namespace {

TEST(TaskThread, RunsTasksInOrderOnOneThreadOfItsOwn) {
  TaskThread worker;
  std::vector<int> order;
  std::vector<std::future<std::thread::id>> ids;
  for (int k = 0; k < 20; ++k) {
    ids.push_back(worker.Run([&order, k] {
      order.push_back(k);
      return std::this_thread::get_id();
    }));
  }
  const std::thread::id first = ids[0].get();
  EXPECT_NE(first, std::this_thread::get_id());
  for (size_t k = 1; k < ids.size(); ++k) EXPECT_EQ(ids[k].get(), first);
  std::vector<int> expected(20);
  for (int k = 0; k < 20; ++k) expected[k] = k;
  EXPECT_EQ(order, expected);
}

TEST(TaskThread, AnErrorComesThroughItsFutureAndTheThreadGoesOn) {
  TaskThread worker;
  std::future<int> failing = worker.Run([]() -> int { throw std::runtime_error("broken.png"); });
  EXPECT_THROW(failing.get(), std::runtime_error);
  EXPECT_EQ(worker.Run([] { return 7; }).get(), 7);
}

TEST(TaskThread, QueuedTasksAreRunBeforeItGoes) {
  int done = 0;
  {
    TaskThread worker;
    for (int k = 0; k < 10; ++k) worker.Run([&done] { ++done; });
  }
  EXPECT_EQ(done, 10);
}

}  // namespace
}  // namespace stereotrack
