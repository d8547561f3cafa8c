#pragma once
// The happens-before edges of an OpenMP thread team that ThreadSanitizer cannot see (Debian's
// libgomp is not instrumented): the fork and join of a parallel region and its barriers. Under
// -fsanitize=thread these tell it what libgomp guarantees, so that the DEM's own
// synchronisation inside a region (atomics) is checked on several threads (tests/threads,
// DemTeam); in other builds they are empty. Internal to src/dem. Use:
//
//   const char fork = 0, barrier = 0;
//   detail::team_fork(&fork);
//   #pragma omp parallel
//   {
//     detail::team_enter(&fork);            // first statement
//     const int thread = detail::team_thread();
//     … detail::team_release(&barrier);
//     #pragma omp barrier
//     detail::team_acquire(&barrier); …
//     detail::team_leave(&fork);           // last statement
//   }
//   detail::team_join(&fork);
//
// The region's block of shared-variable addresses, which the compiler has the master store at
// the pragma and the other threads load on entry, cannot be ordered by a release and an acquire
// in the source: the master's stores are ignored from team_fork to its team_enter, and the other
// threads ignore their loads from team_leave to their next team_enter.
#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
extern "C" void AnnotateIgnoreWritesBegin(const char* file, int line);
extern "C" void AnnotateIgnoreWritesEnd(const char* file, int line);
extern "C" void AnnotateIgnoreReadsBegin(const char* file, int line);
extern "C" void AnnotateIgnoreReadsEnd(const char* file, int line);
#endif

namespace rheochaos::dem::detail {

inline void team_release([[maybe_unused]] const void* token) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(token));
#endif
}

inline void team_acquire([[maybe_unused]] const void* token) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(token));
#endif
}

inline void team_fork(const void* token) {
  team_release(token);
#if defined(__SANITIZE_THREAD__)
  AnnotateIgnoreWritesBegin(__FILE__, __LINE__);
#endif
}

inline int team_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

#if defined(__SANITIZE_THREAD__)
inline bool& ignoring_reads() {
  thread_local bool ignoring = false;
  return ignoring;
}
#endif

inline void team_enter(const void* token) {
#if defined(__SANITIZE_THREAD__)
  if (team_thread() == 0) {
    AnnotateIgnoreWritesEnd(__FILE__, __LINE__);
  } else if (ignoring_reads()) {
    AnnotateIgnoreReadsEnd(__FILE__, __LINE__);
    ignoring_reads() = false;
  }
#endif
  team_acquire(token);
}

inline void team_leave(const void* token) {
  team_release(token);
#if defined(__SANITIZE_THREAD__)
  if (team_thread() != 0 && !ignoring_reads()) {
    AnnotateIgnoreReadsBegin(__FILE__, __LINE__);
    ignoring_reads() = true;
  }
#endif
}

inline void team_join(const void* token) { team_acquire(token); }

}  // namespace rheochaos::dem::detail
