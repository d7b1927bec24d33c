#pragma once
// Runs independent jobs 0 .. count-1 on a few threads, each job writing only its own result slot,
// so what is computed does not depend on the thread count. For analyses whose jobs own their
// state (a walk owns its mjData); evolution has its own evaluator (eval/evaluator.hpp).
#include <cstddef>
#include <functional>

namespace evodyn {

// A thread count as the options take it: <= 0 means one per hardware core.
int resolved_threads(int requested);

// threads <= 0: one per hardware core; 1: on the calling thread. Jobs are handed out in order;
// once one throws, no new job starts, and after the running ones end the exception of the
// lowest-numbered job that threw is rethrown (the one a single thread would have met first).
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

}  // namespace evodyn
