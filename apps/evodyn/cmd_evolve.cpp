// evodyn evolve: run the GA on an experiment into a run folder, or resume one.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/base/shell_word.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/run/evolution_run.hpp"

namespace evodyn::cli {
namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%llds", s);
  return text;
}

// One line per generation on stderr, rewritten in place when stderr is a terminal.
std::function<void(const RunProgress&)> progress_line() {
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  return [terminal](const RunProgress& p) {
    const auto remaining = static_cast<double>(std::max<std::int64_t>(0, p.total_trials - p.stats.trials));
    const double eta = p.session_trials > 0 ? remaining * p.session_seconds / static_cast<double>(p.session_trials) : NAN;
    std::fprintf(stderr, "%sgen %lld  trials %lld/%lld  best %.6g  mean %.6g  best ever %.6g  ETA %s%s%s%s",
                 terminal ? "\r\033[K" : "", static_cast<long long>(p.stats.generation),
                 static_cast<long long>(p.stats.trials), static_cast<long long>(p.total_trials), p.stats.best,
                 p.stats.mean, p.stats.best_ever, duration_text(eta).c_str(), p.task_note.empty() ? "" : "  ",
                 p.task_note.c_str(), terminal ? "" : "\n");
    std::fflush(stderr);
  };
}

// Six significant digits on screen; the files hold the exact values.
std::string brief(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string where_it_stands(const RunSummary& s) {
  // Quoted as the shell needs, so the command can be pasted as it is.
  const std::string continuation = "; continue with: evodyn evolve --resume " + shell_word(s.dir.string());
  if (s.generations == 0) return "before generation 0 finished" + continuation;
  return "after generation " + std::to_string(s.generations - 1) + " (" + std::to_string(s.trials) + " trials)" +
         continuation;
}

// Scripts and schedulers read the last line of stderr and the exit status (130, 143).
int report_stop(const RunSummary& s) {
  std::fprintf(stderr, "evodyn: stopped by %s %s\n", signal_name(s.stopped_by), where_it_stands(s).c_str());
  return exit_status_for(s.stopped_by);
}

// A worker rank of an MPI job was lost: which, in which generation, and how to go on.
int report_lost_worker(const RunSummary& s) {
  std::fprintf(stderr, "evodyn: error: %s in generation %lld; the run stands %s\n", s.lost_worker.c_str(),
               static_cast<long long>(s.lost_in_generation), where_it_stands(s).c_str());
  return 1;
}

// 0, or the exit status of a session a signal stopped or a lost rank ended.
int print_summary(const RunSummary& s) {
  if (s.stopped_by) return report_stop(s);
  if (!s.lost_worker.empty()) return report_lost_worker(s);
  if (!s.finished) {
    std::cout << "paused " << where_it_stands(s) << "\n";
    return 0;
  }
  std::cout << (s.was_already_finished ? "already finished: " : "finished: ") << s.stop_reason << "; "
            << s.trials << " trials, " << s.generations << " generations, " << duration_text(s.seconds)
            << "; best " << brief(s.selected_error) << " (one draw; saved structure #" << s.chosen_rank + 1
            << " by fresh draws)";
  if (s.rescored_mean)
    std::cout << ", re-scored " << brief(*s.rescored_mean) << " +- " << brief(*s.rescored_std)
              << " over " << s.rescore_draws << " draws";
  std::cout << "; results in " << s.dir.string() << "\n";
  return 0;
}

}  // namespace

Command evolve_command() {
  return {"evolve", "Evolve controllers for an experiment into a run folder, or resume one", [](CLI::App& app) {
  struct Options {
    ExperimentOptions experiment;
    std::string model, out, resume, from;
    std::int64_t pause_after = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  o->experiment.add_to(app, false);
  app.add_option("--model", o->model, "Swap the body: another MJCF file (sets task.model)");
  app.add_option("--out", o->out, "Run folder (default: runs/<config name>-seed<N>)");
  app.add_option("--from", o->from, "Start the population around a saved genome (sets run.from), e.g. a planar walker's best.json for walker3d");
  app.add_option("--resume", o->resume, "Continue the run in this folder from its checkpoint");
  app.add_option("--pause-after", o->pause_after, "Stop resumably after this many generations")
      ->check(CLI::Validator([](const std::string& n) { return n.starts_with('-') ? "must not be negative" : ""; },
                             "N >= 0"));
  app.add_flag("--quiet", o->quiet, "No progress line");
  return CommandRun([o] {
    install_stop_handlers();  // its loops check for a stop request
    RunOptions options;
    if (o->experiment.threads) options.threads = static_cast<int>(*o->experiment.threads);
    options.pause_after_generations = o->pause_after;
    if (!o->quiet) options.progress = progress_line();
    options.warn = [](const std::string& message) { std::fprintf(stderr, "\nevodyn: warning: %s\n", message.c_str()); };
    options.build = build_identity();
    options.evaluators = job().evaluators;
    const auto finish_line = [o] { if (!o->quiet && ::isatty(STDERR_FILENO)) std::fputc('\n', stderr); };

    if (!o->resume.empty()) {
      if (!o->experiment.config_path.empty() || !o->experiment.assignments.empty() || o->experiment.seed ||
          !o->model.empty() || !o->out.empty() || !o->from.empty())
        throw Error("--resume continues a run as it was configured: only --threads, --pause-after and --quiet may go with it");
      const RunSummary summary = resume_run(o->resume, tasks(), options);
      finish_line();
      return print_summary(summary);
    }
    if (o->experiment.config_path.empty()) throw Error("evolve: give --config FILE or --resume DIR");
    Config config = o->experiment.load();
    if (!o->model.empty()) {
      if (!config.schema().find("task.model"))
        throw Error("--model: task '" + config.task_name() + "' has no body model (no task.model key)");
      config.set("task.model", o->model);
    }
    if (!o->from.empty()) config.set("run.from", o->from);
    std::filesystem::path out = o->out;
    if (out.empty())
      out = std::filesystem::path("runs") / (std::filesystem::path(o->experiment.config_path).stem().string() +
                                             "-seed" + std::to_string(config.get_int("run.seed")));
    const RunSummary summary = start_run(config, out, tasks(), options);
    finish_line();
    return print_summary(summary);
  });
}};
}

}  // namespace evodyn::cli
