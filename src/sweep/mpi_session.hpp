#pragma once
// MPI for the sweep's driver, kept out of the public headers: the session (MPI_Init_thread with
// MPI_THREAD_FUNNELED — only the main thread calls MPI — and MPI_Finalize in the destructor)
// and the few messages the driver sends. Errors of MPI calls throw std::runtime_error.
#include <optional>
#include <string>

namespace rheochaos::sweep::detail {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

  enum Tag : int { request = 1, row = 2, stopped = 3, error = 4, task = 5 };
  struct Message {
    int source = 0;
    int tag = 0;
    std::string text;
  };
  void send(int destination, int tag, const std::string& text) const;
  // Blocks until a message from `source` arrives.
  [[nodiscard]] Message receive(int source) const;
  // A message from any rank if one is waiting, else empty.
  [[nodiscard]] std::optional<Message> poll() const;
  // Rank 0's `text` to every rank (each receives it).
  [[nodiscard]] std::string broadcast(const std::string& text) const;

 private:
  int rank_ = 0, size_ = 1;
  bool finalise_ = false;
};

}  // namespace rheochaos::sweep::detail
