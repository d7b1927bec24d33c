#pragma once
// Moving messages between ranks over MPI: whole byte messages, probed for before they are
// received, so nothing waits on a message of unknown size. Waiting sleeps rather than spins:
// Open MPI's blocking calls poll a core at 100%, which would take it from the evaluations of a
// rank on the same host.
#include <mpi.h>

#include <chrono>
#include <list>
#include <optional>
#include <vector>

#include "message.hpp"

namespace evodyn::cluster {

inline constexpr int kCommandTag = 1;  // rank 0 -> worker
inline constexpr int kReplyTag = 2;    // worker -> rank 0

struct Received {
  int source;
  MessageReader message;
};

// Sends and returns once the buffer may be reused (small messages: at once).
void send_message(int to, int tag, std::vector<char> bytes);

// The next message with `tag` from `source` (MPI_ANY_SOURCE: anyone), if one has arrived.
std::optional<Received> poll_message(int source, int tag);

// Non-blocking sends, each buffer kept alive until MPI is done with it.
class Outbox {
 public:
  Outbox() = default;
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;
  // Waits for the sends still in flight (their receivers are alive and will take them).
  ~Outbox();
  void post(int to, int tag, std::vector<char> bytes);
  // Forgets the sends whose receivers are gone (MPI completes or drops them on its own).
  void abandon();

 private:
  struct Pending {
    std::vector<char> bytes;
    MPI_Request request;
  };
  void reap();
  std::list<Pending> pending_;
};

// The pause between two looks at an empty mailbox: 20 microseconds, doubling up to a millisecond.
class IdleWait {
 public:
  void pause();
  void reset() { pause_ = kShortest; }

 private:
  static constexpr std::chrono::microseconds kShortest{20}, kLongest{1000};
  std::chrono::microseconds pause_ = kShortest;
};

}  // namespace evodyn::cluster
