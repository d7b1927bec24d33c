// A worker rank: loads the models rank 0 names and evaluates the chunks it sends.
#include <unistd.h>

#include <map>
#include <string>

#include "evodyn/base/stop_request.hpp"
#include "evodyn/config/json_text.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "state.hpp"
#include "transport.hpp"

namespace evodyn {
namespace {

using cluster::MessageKind;
using cluster::MessageReader;
using cluster::MessageWriter;

struct LoadedModel {
  TaskModelPtr model;
  std::unique_ptr<Evaluator> evaluator;
};

class Worker {
 public:
  explicit Worker(Cluster::State& state) : state_(state) {}

  // The exit status: 0 after Quit, 128 + the signal after a stop.
  int serve() {
    cluster::IdleWait idle;
    for (;;) {
      if (stop_requested()) return leave(stop_signal());
      auto received = cluster::poll_message(0, cluster::kCommandTag);
      if (!received) {
        idle.pause();
        continue;
      }
      idle.reset();
      try {
        if (!handle(received->message)) return 0;
      } catch (const StopRequested& stop) {
        return leave(stop.signal());
      } catch (const std::exception& e) {
        // Rank 0 reports it as this rank's error, and the job ends.
        MessageWriter failed(MessageKind::Failed);
        failed.put<std::int64_t>(::getpid());
        failed.put_string(state_.host);
        failed.put_string(e.what());
        cluster::send_message(0, cluster::kReplyTag, failed.take());
      }
    }
  }

 private:
  // false: rank 0 said quit.
  bool handle(MessageReader& m) {
    switch (m.kind()) {
      case MessageKind::Load: return load(m), true;
      case MessageKind::Evaluate: return evaluate(m), true;
      case MessageKind::Free: return models_.erase(m.get<std::uint32_t>()), true;
      case MessageKind::Map: return map(m), true;
      case MessageKind::Quit:
        cluster::send_message(0, cluster::kReplyTag, MessageWriter(MessageKind::Bye).take());
        return false;
      default: throw Error("rank " + std::to_string(state_.rank) + ": an unexpected message from rank 0");
    }
  }

  void load(MessageReader& m) {
    const auto id = m.get<std::uint32_t>();
    const auto threads = m.get<std::int32_t>();
    const std::string source = "the config rank 0 sent";
    const Config config = experiment_from_json(parse_json_text(m.get_string(), source + ": "), source, state_.catalog);
    LoadedModel& loaded = models_[id] = {load_task_model(config, state_.catalog), nullptr};
    loaded.evaluator = make_evaluator(loaded.model, threads);
    MessageWriter reply(MessageKind::Loaded);
    reply.put(id);
    reply.put<std::int32_t>(loaded.evaluator->workers());
    reply.put<std::int64_t>(::getpid());
    reply.put_string(state_.host);
    reply.put_string(loaded.model->fingerprint());
    cluster::send_message(0, cluster::kReplyTag, reply.take());
  }

  void evaluate(MessageReader& m) {
    const auto id = m.get<std::uint32_t>();
    const auto batch = m.get<std::uint64_t>();
    const auto first = m.get<std::uint64_t>();
    const auto param_count = m.get<std::uint32_t>();
    const auto flat = m.get_array<double>();
    const auto seeds = m.get_array<std::uint64_t>();
    if (param_count == 0 || flat.size() != seeds.size() * param_count) throw Error("rank 0 sent a malformed chunk");
    params_.resize(seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i)
      params_[i].assign(flat.begin() + static_cast<std::ptrdiff_t>(i * param_count),
                        flat.begin() + static_cast<std::ptrdiff_t>((i + 1) * param_count));
    const auto found = models_.find(id);
    if (found == models_.end()) throw Error("rank 0 asked for a model this rank never loaded");
    const BatchResult result = found->second.evaluator->evaluate(params_, seeds);
    MessageWriter reply(MessageKind::Results);
    reply.put(batch);
    reply.put(first);
    reply.put_array(std::span<const double>(result.errors));
    reply.put<std::uint64_t>(result.diverged);
    cluster::send_message(0, cluster::kReplyTag, reply.take());
  }

  void map(MessageReader& m) {
    const auto batch = m.get<std::uint64_t>();
    const std::string name = m.get_string();
    const std::string request = m.get_string();
    const auto first = m.get<std::uint64_t>();
    const auto count = m.get<std::uint64_t>();
    const auto job = state_.jobs.find(name);
    if (job == state_.jobs.end()) throw Error("rank 0 asked for a job this rank does not offer: " + name);
    MessageWriter reply(MessageKind::Mapped);
    reply.put(batch);
    reply.put(first);
    reply.put(count);
    for (std::uint64_t k = first; k < first + count; ++k) {
      throw_if_stop_requested();
      reply.put_string(job->second(request, k));
    }
    cluster::send_message(0, cluster::kReplyTag, reply.take());
  }

  int leave(int signal) {
    cluster::send_message(0, cluster::kReplyTag, MessageWriter(MessageKind::Stopping).take());
    return exit_status_for(signal);
  }

  Cluster::State& state_;
  std::map<std::uint32_t, LoadedModel> models_;
  std::vector<std::vector<double>> params_;
};

}  // namespace

int serve_as_worker(Cluster::State& state) {
  install_stop_handlers();
  return Worker(state).serve();
}

}  // namespace evodyn
