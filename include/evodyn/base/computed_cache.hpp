#pragma once
// A bounded, thread-safe cache of values computed from their keys. Each key is computed once while
// it stays cached: a thread asking for a key another thread is computing waits for that result. A
// computation that throws is remembered, and its exception rethrown to every later asker, so a bad
// key costs one attempt. Past `capacity` keys the least recently asked one is dropped; a value
// still in use stays alive with its users.
#include <cstdint>
#include <exception>
#include <list>
#include <map>
#include <memory>
#include <mutex>

namespace evodyn {

template <class Key, class Value>
class ComputedCache {
 public:
  struct Counts {
    std::uint64_t hits = 0;    // asked for a key the cache held (or was computing)
    std::uint64_t misses = 0;  // asked for a key it did not hold: computed
  };

  explicit ComputedCache(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // The value of `key`, computed by compute(key) unless cached.
  template <class Compute>
  std::shared_ptr<const Value> get(const Key& key, Compute&& compute) {
    const std::shared_ptr<Slot> slot = slot_of(key);
    std::call_once(slot->once, [&] {
      try {
        slot->value = compute(key);
      } catch (...) {
        slot->error = std::current_exception();
      }
    });
    if (slot->error) std::rethrow_exception(slot->error);
    return slot->value;
  }

  Counts counts() const {
    std::lock_guard lock(mutex_);
    return counts_;
  }

 private:
  struct Slot {
    std::once_flag once;
    std::shared_ptr<const Value> value;
    std::exception_ptr error;
  };
  using Recency = std::list<Key>;  // most recently asked first
  struct Entry {
    std::shared_ptr<Slot> slot;
    typename Recency::iterator place;
  };

  std::shared_ptr<Slot> slot_of(const Key& key) {
    std::lock_guard lock(mutex_);
    if (const auto it = entries_.find(key); it != entries_.end()) {
      ++counts_.hits;
      recency_.splice(recency_.begin(), recency_, it->second.place);
      return it->second.slot;
    }
    ++counts_.misses;
    if (entries_.size() >= capacity_) {
      entries_.erase(recency_.back());
      recency_.pop_back();
    }
    recency_.push_front(key);
    const auto slot = std::make_shared<Slot>();
    entries_.emplace(key, Entry{slot, recency_.begin()});
    return slot;
  }

  std::size_t capacity_;
  mutable std::mutex mutex_;
  Recency recency_;
  std::map<Key, Entry> entries_;
  Counts counts_;
};

}  // namespace evodyn
