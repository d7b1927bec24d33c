#include "transport.hpp"

#include <string>
#include <thread>

namespace evodyn::cluster {

void send_message(int to, int tag, std::vector<char> bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::optional<Received> poll_message(int source, int tag) {
  int arrived = 0;
  MPI_Message handle;
  MPI_Status status;
  MPI_Improbe(source, tag, MPI_COMM_WORLD, &arrived, &handle, &status);
  if (!arrived) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::vector<char> bytes(static_cast<std::size_t>(size));
  MPI_Mrecv(bytes.data(), size, MPI_BYTE, &handle, MPI_STATUS_IGNORE);
  return Received{status.MPI_SOURCE, MessageReader(std::move(bytes), "rank " + std::to_string(status.MPI_SOURCE))};
}

Outbox::~Outbox() {
  for (auto& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
}

void Outbox::post(int to, int tag, std::vector<char> bytes) {
  reap();
  Pending& p = pending_.emplace_back(Pending{std::move(bytes), MPI_REQUEST_NULL});
  MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p.request);
}

void Outbox::reap() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? pending_.erase(it) : std::next(it);
  }
}

void Outbox::abandon() {
  // A freed request's buffer may still be read by MPI: it is kept until the process ends.
  static std::list<Pending> abandoned;
  for (auto& p : pending_) MPI_Request_free(&p.request);
  abandoned.splice(abandoned.end(), pending_);
}

void IdleWait::pause() {
  std::this_thread::sleep_for(pause_);
  pause_ = std::min(pause_ * 2, kLongest);
}

}  // namespace evodyn::cluster
