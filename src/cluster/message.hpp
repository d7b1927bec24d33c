#pragma once
// The messages between rank 0 and its workers: a kind byte, then fixed-size fields and
// length-prefixed arrays in the hosts' own byte order (every host runs the same build).
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "evodyn/base/error.hpp"

namespace evodyn::cluster {

enum class MessageKind : std::uint8_t {
  // rank 0 -> worker
  Load = 1,   // model id, threads, config JSON: load the task model the config names
  Evaluate,   // model id, batch, first index, parameters (flattened), seeds
  Free,       // model id: drop the model
  Map,        // batch, job name, request, first index, count: run an offered job
  Quit,
  // worker -> rank 0
  Loaded,     // model id, threads, pid, host, fingerprint
  Results,    // batch, first index, errors, genomes that diverged
  Mapped,     // batch, first index, result texts
  Failed,     // pid, host, the error's message
  Stopping,   // the worker was asked to stop (SIGINT, SIGTERM) and leaves the job
  Bye,        // answer to Quit
};

class MessageWriter {
 public:
  explicit MessageWriter(MessageKind kind) { put(kind); }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& value) {
    append(&value, sizeof value);
  }
  template <class T>
  void put_array(std::span<const T> values) {
    put<std::uint64_t>(values.size());
    append(values.data(), values.size_bytes());
  }
  void put_string(std::string_view text) { put_array(std::span<const char>(text.data(), text.size())); }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  void append(const void* data, std::size_t size) {
    const auto* begin = static_cast<const char*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
  }
  std::vector<char> bytes_;
};

// Reads a message back; a message shorter than its fields is an Error naming `from`.
class MessageReader {
 public:
  MessageReader(std::vector<char> bytes, std::string from) : bytes_(std::move(bytes)), from_(std::move(from)) {
    kind_ = get<MessageKind>();
  }
  MessageKind kind() const { return kind_; }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  T get() {
    T value;
    take(&value, sizeof value);
    return value;
  }
  template <class T>
  std::vector<T> get_array() {
    const auto count = get<std::uint64_t>();
    if (count > (bytes_.size() - position_) / sizeof(T)) throw Error(from_ + ": a message shorter than its array");
    std::vector<T> values(count);
    take(values.data(), count * sizeof(T));
    return values;
  }
  std::string get_string() {
    const auto chars = get_array<char>();
    return {chars.begin(), chars.end()};
  }

 private:
  void take(void* out, std::size_t size) {
    if (size > bytes_.size() - position_) throw Error(from_ + ": a truncated message");
    std::memcpy(out, bytes_.data() + position_, size);
    position_ += size;
  }
  std::vector<char> bytes_;
  std::string from_;
  std::size_t position_ = 0;
  MessageKind kind_{};
};

}  // namespace evodyn::cluster
