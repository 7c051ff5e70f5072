#pragma once
/// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT), service-internal: the map
/// lock. When the SCHED_FIFO ingest thread waits for the map while the planner (SCHED_OTHER)
/// takes its snapshot, the planner runs at the ingest thread's priority until it unlocks,
/// so no thread of middle priority can stretch the wait. Lockable (std::lock_guard,
/// std::unique_lock with try_to_lock). Without a real-time waiter it is a plain mutex.

#include <pthread.h>

namespace snbv {

class PiMutex {
 public:
  PiMutex() noexcept {
    pthread_mutexattr_t a;
    pthread_mutexattr_init(&a);
    (void)pthread_mutexattr_setprotocol(&a, PTHREAD_PRIO_INHERIT);  // falls back to a plain mutex
    pthread_mutex_init(&m_, &a);
    pthread_mutexattr_destroy(&a);
  }
  ~PiMutex() { pthread_mutex_destroy(&m_); }
  PiMutex(const PiMutex&) = delete;
  PiMutex& operator=(const PiMutex&) = delete;

  void lock() noexcept { (void)pthread_mutex_lock(&m_); }
  [[nodiscard]] bool try_lock() noexcept { return pthread_mutex_trylock(&m_) == 0; }
  void unlock() noexcept { (void)pthread_mutex_unlock(&m_); }

 private:
  pthread_mutex_t m_;
};

}  // namespace snbv
