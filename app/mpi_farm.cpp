#include "mpi_farm.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/input_error.hpp"
#include "stop_on_signals.hpp"
#include "threads_option.hpp"

#if REGOLITH_HAVE_MPI
#include <mpi.h>
#endif

namespace regolith::app {

bool launched_by_mpi() {
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    const char* v = std::getenv(size);
    if (v && std::atoi(v) > 1) return true;
  }
  // srun with PMIx sets PMIX_RANK but the size only in the PMIx server: Slurm's own count says.
  const char* tasks = std::getenv("SLURM_NTASKS");
  return std::getenv("PMIX_RANK") && tasks && std::atoi(tasks) > 1;
}

#if !REGOLITH_HAVE_MPI

MpiWorld::MpiWorld() {
  throw InputError(
      "started by an MPI launcher, but this build has no MPI (rebuild with libopenmpi-dev "
      "installed and -DREGOLITH_MPI=ON, or run without mpirun and use --jobs)");
}
MpiWorld::~MpiWorld() = default;
void MpiWorld::on_rank0_or_stop(const std::function<void()>& work) { work(); }
std::string MpiWorld::broadcast(const std::string& text) { return text; }
void MpiWorld::run_cases(const std::vector<LuneCase>&, const BatchOptions&) {}
void MpiWorld::finalize() {}

#else

namespace {

constexpr int tag_request = 1, tag_reply = 2;
constexpr int no_case = -1;

// What a rank tells rank 0 when it asks for work: the case it just ran (or none) and how it
// ended (case_outcome's code).
struct Report {
  int index = no_case;
  int outcome = 0;
};

std::size_t threads_per_case(int node_size) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return threads_asked_or(
      std::max<std::size_t>(1, cores / static_cast<unsigned>(std::max(1, node_size))));
}

// One case as a child process, watched without blocking; a stop request is passed on to it.
class RunningCase {
 public:
  RunningCase(const LuneCase& c, const BatchOptions& o, std::size_t threads, int index)
      : index_(index), pid_(start_case_process(c, o, threads)) {}
  int index() const { return index_; }
  /// The wait status once the child has ended.
  std::optional<int> poll() {
    if (stop_requested().load() && !forwarded_) {
      ::kill(pid_, SIGTERM);  // it checkpoints and exits with status 3
      forwarded_ = true;
    }
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) return status;
    return std::nullopt;
  }

 private:
  int index_;
  pid_t pid_;
  bool forwarded_ = false;
};

void pause_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

}  // namespace

MpiWorld::MpiWorld() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  finalized_ = false;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_size_);
  MPI_Comm_free(&node);
}

MpiWorld::~MpiWorld() { finalize(); }

void MpiWorld::finalize() {
  if (finalized_) return;
  finalized_ = true;
  MPI_Finalize();
}

void MpiWorld::on_rank0_or_stop(const std::function<void()>& work) {
  int ok = 1;
  std::exception_ptr error;
  if (rank_ == 0) {
    try {
      work();
    } catch (...) {
      ok = 0;
      error = std::current_exception();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (ok) return;
  if (rank_ == 0) std::rethrow_exception(error);
  throw CLI::RuntimeError(0);
}

std::string MpiWorld::broadcast(const std::string& text) {
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(out.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

void MpiWorld::run_cases(const std::vector<LuneCase>& cases, const BatchOptions& o) {
  StopOnSignals signals;
  const std::size_t threads = threads_per_case(node_size_);
  // 0: every case finished; 2: some failed; 3: some stopped (and none failed).
  int verdict = 0;
  if (rank_ != 0) {
    Report last;
    while (true) {
      int next = no_case;
      MPI_Send(&last, 2, MPI_INT, 0, tag_request, MPI_COMM_WORLD);
      MPI_Recv(&next, 1, MPI_INT, 0, tag_reply, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (next == no_case) break;
      RunningCase running(cases[static_cast<std::size_t>(next)], o, threads, next);
      std::optional<int> status;
      while (!(status = running.poll())) pause_briefly();
      last = {next, case_outcome(*status)};
      if (last.outcome != 0 && last.outcome != 3)
        fmt::print(stderr, "regolith: rank {}: {}\n", rank_,
                   case_failure(cases[static_cast<std::size_t>(next)], o, last.outcome));
    }
    MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);  // rank 0's, once all cases are done
  } else {
    std::size_t next = 0;
    int retired = 0;
    bool stopping = false;
    std::vector<std::string> failures;
    std::optional<RunningCase> own;
    auto take = [&](int rank) -> int {  // the next case to run on `rank`, or none
      while (!stopping && !stop_requested().load() && next < cases.size()) {
        const std::size_t k = next++;
        if (!case_finished(cases[k])) {
          if (!o.quiet)
            fmt::print(stderr, "== {} started on rank {} ({} of {}; log: {})\n", cases[k].name,
                       rank, k + 1, cases.size(),
                       (o.work_dir / "logs" / (cases[k].name + ".log")).string());
          return static_cast<int>(k);
        }
      }
      return no_case;
    };
    auto record = [&](int index, int outcome) {
      const LuneCase& c = cases[static_cast<std::size_t>(index)];
      if (outcome == 0) {
        if (!o.quiet) fmt::print(stderr, "== {} finished\n", c.name);
      } else if (outcome == 3) {
        stopping = true;
        if (!o.quiet) fmt::print(stderr, "== {} stopped with a checkpoint\n", c.name);
      } else {
        failures.push_back(case_failure(c, o, outcome));
      }
    };
    bool own_done = false;
    while (true) {
      if (!own && !own_done) {
        const int k = take(0);
        if (k == no_case) own_done = true;
        else own.emplace(cases[static_cast<std::size_t>(k)], o, threads, k);
      }
      int waiting = 0;
      MPI_Status probe;
      MPI_Iprobe(MPI_ANY_SOURCE, tag_request, MPI_COMM_WORLD, &waiting, &probe);
      if (waiting) {
        Report report;
        MPI_Recv(&report, 2, MPI_INT, probe.MPI_SOURCE, tag_request, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        if (report.index != no_case) record(report.index, report.outcome);
        const int k = take(probe.MPI_SOURCE);
        MPI_Send(&k, 1, MPI_INT, probe.MPI_SOURCE, tag_reply, MPI_COMM_WORLD);
        if (k == no_case) ++retired;
        continue;
      }
      if (own) {
        if (const auto status = own->poll()) {
          record(own->index(), case_outcome(*status));
          own.reset();
          continue;
        }
      }
      if (own_done && !own && retired == size_ - 1) break;
      pause_briefly();
    }
    if (stop_requested().load()) stopping = true;
    verdict = !failures.empty() ? 2 : stopping ? 3 : 0;
    MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);
    throw_if_failed(failures);
  }
  if (verdict == 0) return;
  throw CLI::RuntimeError(rank_ == 0 ? verdict : 0);
}

#endif

}  // namespace regolith::app
