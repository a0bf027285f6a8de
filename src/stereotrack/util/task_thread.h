#pragma once

// One thread that runs the tasks handed to it, in order, for as long as it lives: for work that
// runs beside the caller frame after frame (a camera's half of reading a pair, the right image's
// corners). A thread started per frame (std::async) costs its start every frame, and with
// glibc lets a long run's resident memory creep up: planes replayed live grew 198 -> 209 MB in
// 10 000 frames with the live heap flat (heaptrack), and stayed flat without the per-frame
// threads.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

namespace stereotrack {

class TaskThread {
 public:
  TaskThread() : thread_([this] { Loop(); }) {}
  // Runs the tasks still queued, then joins.
  ~TaskThread() {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  TaskThread(const TaskThread&) = delete;
  TaskThread& operator=(const TaskThread&) = delete;

  // Queues `task`; its future gives the result, or rethrows what it threw.
  template <typename Task>
  std::future<std::invoke_result_t<Task>> Run(Task task) {
    auto packaged =
        std::make_shared<std::packaged_task<std::invoke_result_t<Task>()>>(std::move(task));
    std::future<std::invoke_result_t<Task>> result = packaged->get_future();
    {
      std::lock_guard lock(mutex_);
      tasks_.emplace_back([packaged] { (*packaged)(); });
    }
    wake_.notify_all();
    return result;
  }

 private:
  void Loop() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return quit_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // quit, with nothing left
      std::function<void()> task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      task();  // a packaged task: what it throws goes to its future
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  bool quit_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace stereotrack
