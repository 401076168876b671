// The engine's benchmark on the workload of bench/bed_workload.hpp (issue 4): a settled bed of
// 5000 grains, periodic in x and y, 0.3 m and 0.1 m wide. For each width it prints
//   - grain-steps per second on each thread count (median of the repeats, min and max),
//   - contacts per grain and neighbour-list rebuilds,
//   - where a step's time goes (pair forces, walls and fields, neighbour list, integration),
//   - the bare contact kernel's cost per step (the law alone; the contact-force pass) and the
//     whole step's ratio to each, from rounds that time the three in turn,
// and with --scaling the rate per core of the same bed made 10, 100 and 200 times wider
// (5e4, 5e5, 1e6 grains), each round's against the 5000-grain bed timed just before, with the
// memory per grain, and with --moving the first bed set sliding
// (bench::stirred_bed), whose list is rebuilt every few steps. Settled beds are written as CSV for
// bench/compare_lammps.py, which bench/run_bed_benchmark.sh runs in the same invocation.

#include <omp.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <tuple>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bare_kernel.hpp"
#include "bed_workload.hpp"
#include "cpu_pinning.hpp"
#include "io/run_output.hpp"

namespace {

using namespace regolith;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Spread {
  double median, min, max;
};

Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

struct Timing {
  double rate;  // grain-steps/s
  std::size_t rebuilds;
  double contacts_per_grain;
  double entries_per_grain;  // pairs on the neighbour list, touching or not
};

// Every simulation of this run re-orders its grains this often [steps] (--reorder).
std::size_t reorder_interval = 1000;
// Every one-thread timing runs on this CPU (--cpu; negative: wherever the scheduler puts it).
int one_thread_cpu = -1;

// Pins a one-thread timing to `cpu` while in scope (bench/cpu_pinning.hpp); a timing on more
// threads is left to the scheduler.
bench::PinnedToCpu pinned_if_alone(int threads, int cpu = one_thread_cpu) {
  return bench::PinnedToCpu(threads == 1 ? cpu : -1);
}

Timing time_steps(const state::ParticleState& grains, const bench::BedBox& box, std::size_t steps,
                  int threads, int cpu = one_thread_cpu) {
  const auto pin = pinned_if_alone(threads, cpu);
  auto sim = bench::make_bed_simulation(grains, box, false, threads, reorder_interval);
  sim->run(10);  // the first list and warm caches
  const std::size_t builds = sim->neighbors().builds();
  const auto t0 = std::chrono::steady_clock::now();
  sim->run(steps);
  const double wall = seconds_since(t0);
  return {static_cast<double>(grains.owned) * static_cast<double>(steps) / wall,
          sim->neighbors().builds() - builds,
          2.0 * static_cast<double>(sim->last_tally().contacts) / static_cast<double>(grains.owned),
          static_cast<double>(sim->neighbors().entries()) / static_cast<double>(grains.owned)};
}

struct RepeatedTiming {
  Spread rate;  // grain-steps/s over the repeats
  Timing last;  // the last repeat's, for its counts
};

RepeatedTiming repeated_timing(const state::ParticleState& grains, const bench::BedBox& box,
                               std::size_t steps, int threads, int repeats) {
  std::vector<double> rates;
  Timing last{};
  for (int r = 0; r < repeats; ++r) {
    last = time_steps(grains, box, steps, threads);
    rates.push_back(last.rate);
  }
  return {spread(rates), last};
}

// Each CPU's speed on one thread (at most eight of them, and one_thread_cpu), the bed timed on
// each in turn, `rounds` times: shows whether the cores ran alike during the benchmark.
void probe_cpus(const state::ParticleState& bed, const bench::BedBox& box, int rounds,
                const char* when) {
  std::vector<int> cpus = bench::allowed_cpus();
  if (cpus.size() > 8) cpus.resize(8);
  if (one_thread_cpu >= 0 && std::find(cpus.begin(), cpus.end(), one_thread_cpu) == cpus.end())
    cpus.push_back(one_thread_cpu);
  const std::size_t steps = 2000;
  std::vector<std::vector<double>> rates(cpus.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t c = 0; c < cpus.size(); ++c)
      rates[c].push_back(time_steps(bed, box, steps, 1, cpus[c]).rate);
  std::string line;
  for (std::size_t c = 0; c < cpus.size(); ++c) {
    const Spread s = spread(rates[c]);
    line += fmt::format("{}CPU {} {:.4g} ({:.4g}-{:.4g})", c > 0 ? "; " : "", cpus[c], s.median,
                        s.min, s.max);
  }
  fmt::print(
      "cpu probe {} (one thread, {} steps, {} round{} visiting the CPUs in turn; "
      "grain-steps/s median, min-max): {}\n",
      when, steps, rounds, rounds > 1 ? "s" : "", line);
}

// "; 1.85 x one thread" after a figure on more than one thread, once the one-thread one is known.
std::string versus_one_thread(int threads, double rate, double one_thread_rate) {
  return threads > 1 && one_thread_rate > 0.0
             ? fmt::format("; {:.2f} x one thread", rate / one_thread_rate)
             : std::string();
}

// Resident memory now [bytes] (VmRSS).
double resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return 1024.0 * kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1.0;
}

void breakdown(const state::ParticleState& bed, const bench::BedBox& box, std::size_t steps,
               int threads) {
  const auto pin = pinned_if_alone(threads);
  auto timed = bench::make_bed_simulation(bed, box, true, threads, reorder_interval);
  timed->run(10);
  const sim::PhaseTimes before = timed->phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  timed->run(steps);
  const double wall = seconds_since(t0);
  const sim::PhaseTimes& after = timed->phase_times();
  const auto share = [wall](double a, double b) { return 100.0 * (a - b) / wall; };
  fmt::print(
      "  step breakdown ({} thread{}, {} steps, {:.3g} s): pair forces {:.1f} %, walls and fields "
      "{:.1f} %, neighbour list {:.1f} %, integration {:.1f} %, other {:.1f} % (no output)\n",
      threads, threads > 1 ? "s" : "", steps, wall, share(after.pair_forces, before.pair_forces),
      share(after.walls_and_fields, before.walls_and_fields),
      share(after.neighbors, before.neighbors), share(after.integration, before.integration),
      100.0 * (wall - (after.total() - before.total())) / wall);
}

// Seconds of one call of `pass` (a pass over the whole bed's contacts, returning a checksum),
// from a series of 2000 calls.
template <class Pass>
double seconds_per_pass(Pass&& pass) {
  const int passes = 2000;
  double checksum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < passes; ++k) checksum += pass();
  const double seconds = seconds_since(t0) / passes;
  if (checksum == 42.0) fmt::print(" ");  // keeps the work observable
  return seconds;
}

// The whole step against the bare kernel in its two readings (bench/bare_kernel.hpp): the law
// alone over the bed's contacts, and the contact-force pass over its contact list, each as
// seconds per step of the whole bed. Measured in rounds that time the three one after the
// other, one thread, so each round's ratios come from one stretch of the VM (whose speed moves
// by 30 % between stretches; a ratio of figures taken minutes apart moved with it).
struct KernelRatios {
  Spread step_over_kernel, step_over_pass;
  double kernel, pass;  // [s per step of the bed], medians
};

KernelRatios kernel_ratios(const state::ParticleState& bed, const bench::BedBox& box,
                           std::size_t steps, int rounds) {
  bench::ContactList contacts = bench::bed_contacts(bed, box);
  bench::ContactPass pass = bench::bed_contact_pass(bed, box);
  const contact::ContactParameters p = bench::bed_contact();
  const bench::BedLaw law{&p, p.normal_damping};
  std::vector<double> over_kernel, over_pass, kernels, passes;
  const auto pin = pinned_if_alone(1);
  for (int r = 0; r < rounds; ++r) {
    const double step = static_cast<double>(bed.owned) / time_steps(bed, box, steps, 1).rate;
    const double kernel =
        seconds_per_pass([&] { return bench::kernel_pass(law, contacts, bench::time_step); });
    const double whole_pass =
        seconds_per_pass([&] { return bench::contact_pass(law, pass, bench::time_step); });
    over_kernel.push_back(step / kernel);
    over_pass.push_back(step / whole_pass);
    kernels.push_back(kernel);
    passes.push_back(whole_pass);
  }
  return {spread(over_kernel), spread(over_pass), spread(kernels).median, spread(passes).median};
}

// "grain-steps/s median R (min, max); per round / BASE: Q (min-max)" for rounds' rates and their
// ratios to a base timed in the same round.
std::string rates_per_round(const std::vector<double>& rates, const std::vector<double>& ratios,
                            const char* base, int digits) {
  const Spread s = spread(rates);
  const Spread q = spread(ratios);
  return fmt::format(
      "grain-steps/s median {:.4g} (min {:.4g}, max {:.4g}); per round / {}: {:.{}f} "
      "({:.{}f}-{:.{}f})",
      s.median, s.min, s.max, base, q.median, digits, q.min, digits, q.max, digits);
}

// The bed's grains in another order, every column moved together (ParticleState::permute),
// numbered anew in that order, as a file another program wrote would number them.
state::ParticleState in_order(state::ParticleState bed, const std::vector<std::uint32_t>& order) {
  bed.permute(order);
  std::iota(bed.id.begin(), bed.id.end(), std::uint64_t{0});
  return bed;
}

// Three orders a user's file may list a bed in: as settled here (sorted along x), layered by
// height (layers one mean diameter thick, each along y then x: how a bed poured from a lattice
// filled layer by layer is numbered, as by LAMMPS' create_atoms), and shuffled (seeded).
std::vector<std::pair<std::string, state::ParticleState>> bed_orders(
    const state::ParticleState& bed) {
  const std::size_t n = bed.owned;
  std::vector<std::uint32_t> identity(n);
  std::iota(identity.begin(), identity.end(), 0u);
  std::vector<std::uint32_t> layered = identity;
  const double layer = 0.025;  // [m], the workload's mean diameter
  auto key = [&](std::uint32_t i) {
    const Vec3& x = bed.position[i];
    return std::tuple(std::floor(x.z / layer), std::floor(x.y / layer), x.x);
  };
  std::sort(layered.begin(), layered.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> shuffled = identity;
  std::mt19937_64 random(20261220);
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  return {{"as settled (along x)", bed},
          {"layered by height", in_order(bed, layered)},
          {"shuffled", in_order(bed, shuffled)}};
}

// The bed in each order of bed_orders on each thread count, with the engine's re-ordering
// (`reorder_interval`, so the first step sorts it) and without it (the order kept, as the
// engine ran every scene before the drivers sorted them): rates and their ratio to the first
// order's, from rounds that time every case in turn.
void time_orders(const state::ParticleState& bed, const bench::BedBox& box, std::size_t steps,
                 const std::vector<int>& threads, int repeats,
                 const std::filesystem::path& shuffled_csv) {
  const auto orders = bed_orders(bed);
  // The shuffled bed for bench/compare_lammps.py, so both codes run the same file.
  std::filesystem::create_directories(shuffled_csv.parent_path());
  io::write_grain_csv(shuffled_csv, orders.back().second, std::nullopt);
  const std::size_t sorted_interval = reorder_interval;
  for (const std::size_t interval : {sorted_interval, std::size_t{0}}) {
    if (interval == 0 && sorted_interval == 0) break;
    reorder_interval = interval;
    fmt::print("grain orders, {} ({} steps, {} rounds timing every order in turn):\n",
               interval > 0 ? fmt::format("re-ordered every {} steps from step 0", interval)
                            : std::string("never re-ordered (the order kept)"),
               steps, repeats);
    for (const int t : threads) {
      std::vector<std::vector<double>> rates(orders.size()), ratios(orders.size());
      for (int r = 0; r < repeats; ++r) {
        for (std::size_t o = 0; o < orders.size(); ++o) {
          rates[o].push_back(time_steps(orders[o].second, box, steps, t).rate);
          ratios[o].push_back(rates[o].back() / rates[0].back());
        }
      }
      for (std::size_t o = 0; o < orders.size(); ++o) {
        fmt::print("  {} thread{}, {:<22}: {}\n", t, t > 1 ? "s" : " ", orders[o].first,
                   rates_per_round(rates[o], ratios[o], "as settled", 3));
      }
    }
  }
  reorder_interval = sorted_interval;
}

// A busy loop in a child process pinned to `cpu` while this object lives: another program
// sharing a core with the run.
class BusyNeighbour {
 public:
  explicit BusyNeighbour(int cpu) : pid_(fork()) {
    if (pid_ == 0) {  // the child only spins: nothing of the parent's state is touched
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      sched_setaffinity(0, sizeof one, &one);
      volatile unsigned long spins = 0;
      while (true) spins = spins + 1u;
    }
  }
  ~BusyNeighbour() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  BusyNeighbour(const BusyNeighbour&) = delete;
  BusyNeighbour& operator=(const BusyNeighbour&) = delete;
  bool running() const { return pid_ > 0; }

 private:
  pid_t pid_;
};

// The bed beside a busy loop pinned to `busy_cpu`, on one thread, on two, and on the engine's
// default (threads 0: the team sized from the free cores, SimulationOptions::adapt_threads),
// each for `seconds` of wall clock from its start (what a user's run sees, the team's first
// second included), none pinned: rates, their ratio to one thread in the same round, and the
// default's team at the end.
void time_beside_busy_core(const state::ParticleState& bed, const bench::BedBox& box,
                           double seconds, int busy_cpu, int repeats) {
  const BusyNeighbour busy(busy_cpu);
  if (!busy.running()) {
    fmt::print("busy core: cannot start the busy loop (fork failed)\n");
    return;
  }
  const std::vector<int> teams{1, 2, 0};
  std::vector<std::vector<double>> rates(teams.size()), ratios(teams.size());
  int last_team = 0;
  std::size_t changes = 0;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t k = 0; k < teams.size(); ++k) {
      auto sim = bench::make_bed_simulation(bed, box, false, teams[k], reorder_interval);
      std::size_t steps = 0;
      const auto t0 = std::chrono::steady_clock::now();
      while (seconds_since(t0) < seconds) {
        sim->run(100);
        steps += 100;
      }
      rates[k].push_back(static_cast<double>(bed.owned) * static_cast<double>(steps) /
                         seconds_since(t0));
      ratios[k].push_back(rates[k].back() / rates[0].back());
      if (teams[k] == 0) {
        last_team = sim->threads();
        changes = sim->team_changes();
      }
    }
  }
  fmt::print(
      "busy core (a busy loop pinned to CPU {}; each run {} s of wall clock from its start, "
      "unpinned; {} rounds):\n",
      busy_cpu, seconds, repeats);
  for (std::size_t k = 0; k < teams.size(); ++k) {
    const std::string team =
        teams[k] == 0 ? std::string("default threads (sized from free)")
                      : fmt::format("{} thread{}", teams[k], teams[k] > 1 ? "s" : "");
    fmt::print("  {:<34}: {}{}\n", team, rates_per_round(rates[k], ratios[k], "one thread", 2),
               teams[k] == 0 ? fmt::format("; last round's team: {} thread{}, {} change{}",
                                           last_team, last_team > 1 ? "s" : "", changes,
                                           changes == 1 ? "" : "s")
                             : std::string());
  }
}
}  // namespace

int run_benchmark(int argc, char** argv) {
  CLI::App app{"DEM engine benchmark on the settled periodic bed of bench/bed_workload.hpp"};
  std::size_t grains = 5000;
  std::size_t steps = 20000;
  int repeats = 3;
  std::vector<double> widths{0.3, 0.1};
  std::vector<int> threads{1, 2};
  std::string out = "bench-out";
  std::string json_path;
  bool scaling = false;
  bool reuse_beds = false;
  bool rates_only = false;
  bool moving = false;
  bool probe = false;
  bool orders = false;
  double busy_seconds = 0.0;
  app.add_option("--grains", grains, "Grains in the bed")->capture_default_str();
  app.add_option("--steps", steps, "Timed steps per repeat")->capture_default_str();
  app.add_option("--repeats", repeats, "Repeats (median, min and max reported)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--widths", widths, "Bed widths [m] (periodic along y)")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts to time")->capture_default_str();
  app.add_option("--out", out, "Folder for the settled beds (bed_<width>.csv)")
      ->capture_default_str();
  app.add_option("--json", json_path,
                 "Also write the medians here (for bench/compare_lammps.py --ours)");
  app.add_option("--reorder", reorder_interval,
                 "Re-order the grains along a Morton curve every this many steps (0: never, "
                 "the bed's own order along x)")
      ->capture_default_str();
  app.add_option("--cpu", one_thread_cpu,
                 "Run every one-thread timing on this CPU, so that the ratios of one-thread "
                 "figures compare the same core (bench/cpu_pinning.hpp); negative: do not pin")
      ->capture_default_str();
  app.add_flag("--orders", orders,
               "Also time the first bed in three orders (as settled, layered by height, "
               "shuffled), re-ordered by the engine and not, on each thread count");
  app.add_option("--busy-core", busy_seconds,
                 "Also time the first bed beside a busy loop pinned to the first CPU: one "
                 "thread, two, and the default team, each for this many seconds of wall clock")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--probe-cpus", probe,
               "Time the first bed on one thread on each CPU in turn, before and after the "
               "other measurements");
  app.add_flag("--reuse-beds", reuse_beds,
               "Read the settled beds from --out where an earlier run wrote them, instead of "
               "settling again (the same beds, bit for bit)");
  app.add_flag("--rates-only", rates_only,
               "Time the rates only: no step breakdown, no bare kernel (for rounds alternating "
               "with LAMMPS, bench/compare_lammps.py --regolith)");
  app.add_flag("--scaling", scaling,
               "Also time the 0.3 m bed made 10, 100 and 200 times wider (5e4, 5e5, 1e6 "
               "grains) and report memory per grain");
  app.add_flag("--moving", moving,
               "Also time the first bed set sliding (bench::stirred_bed), its neighbour list "
               "rebuilt every few steps, for at most 3000 steps");
  CLI11_PARSE(app, argc, argv);
  if (one_thread_cpu >= 0) {
    const std::vector<int> cpus = bench::allowed_cpus();
    if (std::find(cpus.begin(), cpus.end(), one_thread_cpu) == cpus.end()) {
      fmt::print(stderr, "--cpu {}: this process may run on CPUs {} only\n", one_thread_cpu,
                 fmt::join(cpus, ", "));
      return 1;
    }
  }
  // Each figure as soon as it is measured, also into a log file (a full run takes minutes).
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  std::filesystem::create_directories(out);
  fmt::print(
      "workload: {} grains, d 2-3 cm, periodic x and y, {} m long, dt {} s, {} steps x {} "
      "repeats, up to {} OpenMP threads available, grains re-ordered every {} steps, one-thread "
      "timings {}\n",
      grains, bench::bed_length, bench::time_step, steps, repeats, omp_get_max_threads(),
      reorder_interval,
      one_thread_cpu >= 0 ? fmt::format("on CPU {}", one_thread_cpu) : std::string("not pinned"));
  state::ParticleState first_bed;
  double one_thread_rate = 0.0;
  nlohmann::json summary = nlohmann::json::object();
  for (const double width : widths) {
    const bench::BedBox box{bench::bed_length, width};
    const auto csv = std::filesystem::path(out) / fmt::format("bed_{}.csv", width);
    const state::ParticleState bed = reuse_beds && std::filesystem::exists(csv)
                                         ? bench::read_bed(csv)
                                         : bench::settled_bed(grains, box, csv);
    if (bed.owned != grains) {
      fmt::print(stderr,
                 "{}: {} grains, not the {} asked for (--grains); remove it or run without "
                 "--reuse-beds\n",
                 csv.string(), bed.owned, grains);
      return 1;
    }
    if (first_bed.owned == 0) {
      first_bed = bed;
      if (probe) probe_cpus(bed, box, repeats, "before");
    }
    fmt::print("bed {} m wide ({}):\n", width, csv.string());
    double rate_1 = 0.0;
    for (const int t : threads) {
      const auto [s, last] = repeated_timing(bed, box, steps, t, repeats);
      if (t == 1) rate_1 = s.median;
      summary[fmt::format("{}", width)][std::to_string(t)] = s.median;
      fmt::print(
          "  regolith {} thread{}: grain-steps/s median {:.4g} (min {:.4g}, max {:.4g}); "
          "{:.2f} contacts per grain, {:.2f} list pairs per grain, {} list rebuilds{}\n",
          t, t > 1 ? "s" : "", s.median, s.min, s.max, last.contacts_per_grain,
          last.entries_per_grain, last.rebuilds, versus_one_thread(t, s.median, rate_1));
    }
    if (width == widths.front()) one_thread_rate = rate_1;
    if (rates_only) continue;
    for (const int t : threads) breakdown(bed, box, std::min<std::size_t>(steps, 5000), t);
    const std::size_t round_steps = std::min<std::size_t>(steps, 5000);
    const KernelRatios k = kernel_ratios(bed, box, round_steps, repeats);
    fmt::print(
        "  bare contact kernel (the law alone): {:.3g} s per step of the bed ({:.4g} "
        "grain-steps/s); contact-force pass over the contact list (gather, law, forces added "
        "back): {:.3g} s per step ({:.4g} grain-steps/s)\n",
        k.kernel, static_cast<double>(bed.owned) / k.kernel, k.pass,
        static_cast<double>(bed.owned) / k.pass);
    fmt::print(
        "  whole step (1 thread, {} steps) / kernel, in {} round{} timing the three in turn: "
        "median {:.2f} (min {:.2f}, max {:.2f}); whole step / pass: median {:.2f} (min {:.2f}, "
        "max {:.2f})\n",
        round_steps, repeats, repeats > 1 ? "s" : "", k.step_over_kernel.median,
        k.step_over_kernel.min, k.step_over_kernel.max, k.step_over_pass.median,
        k.step_over_pass.min, k.step_over_pass.max);
  }
  if (orders && first_bed.owned > 0)
    time_orders(first_bed, bench::BedBox{bench::bed_length, widths.front()},
                std::min<std::size_t>(steps, 5000), threads, repeats,
                std::filesystem::path(out) / "shuffled" / fmt::format("bed_{}.csv", widths.front()));
  if (busy_seconds > 0.0 && first_bed.owned > 0)
    time_beside_busy_core(first_bed, bench::BedBox{bench::bed_length, widths.front()},
                          busy_seconds, bench::allowed_cpus().front(), repeats);
  if (moving && first_bed.owned > 0) {
    const bench::BedBox box{bench::bed_length, widths.front()};
    const state::ParticleState stirred = bench::stirred_bed(first_bed);
    const std::size_t moving_steps = std::min<std::size_t>(steps, 3000);
    fmt::print("moving bed ({} m bed set sliding, {} steps):\n", widths.front(), moving_steps);
    double rate_1 = 0.0;
    for (const int t : threads) {
      const auto [s, last] = repeated_timing(stirred, box, moving_steps, t, repeats);
      if (t == 1) rate_1 = s.median;
      fmt::print(
          "  regolith {} thread{}: grain-steps/s median {:.4g} (min {:.4g}, max {:.4g}); "
          "{} list rebuilds (one per {:.1f} steps){}\n",
          t, t > 1 ? "s" : "", s.median, s.min, s.max, last.rebuilds,
          static_cast<double>(moving_steps) /
              static_cast<double>(std::max<std::size_t>(1, last.rebuilds)),
          versus_one_thread(t, s.median, rate_1));
    }
    if (!rates_only)
      for (const int t : threads) breakdown(stirred, box, moving_steps, t);
  }
  if (scaling && first_bed.owned > 0) {
    const bench::BedBox box{bench::bed_length, widths.front()};
    fmt::print(
        "scaling ({} m bed made wider; per core, ratio to the {}-grain 1-thread rate "
        "{:.4g}):\n",
        widths.front(), grains, one_thread_rate);
    // One base run first: the allocator then holds what each round's base run takes (a
    // 5000-grain simulation), and the resident growth below is the large bed's.
    time_steps(first_bed, box, 100, 1);
    for (const std::size_t copies : {std::size_t{10}, std::size_t{100}, std::size_t{200}}) {
      const double rss_before = resident_bytes();
      auto [big, big_box] = bench::repeated_bed(first_bed, box, copies);
      const std::size_t n = big.owned;
      const std::size_t big_steps = std::max<std::size_t>(100, 100000000 / n);
      // Each round's base: 2.5e7 grain-steps of the 5000-grain bed (about 2 s).
      const std::size_t base_steps = std::max<std::size_t>(100, 25000000 / first_bed.owned);
      for (const int t : threads) {
        std::vector<double> rates, round_ratios;
        double memory = 0.0;
        double engine = 0.0;
        for (int r = 0; r < repeats; ++r) {
          // The 5000-grain bed on one thread just before, as this round's own base.
          const double base = time_steps(first_bed, box, base_steps, 1).rate;
          const auto pin = pinned_if_alone(t);
          auto sim = bench::make_bed_simulation(big, big_box, false, t, reorder_interval);
          sim->run(10);
          const auto t0 = std::chrono::steady_clock::now();
          sim->run(big_steps);
          rates.push_back(static_cast<double>(n) * static_cast<double>(big_steps) /
                          seconds_since(t0) / t);
          round_ratios.push_back(rates.back() / base);
          memory = std::max(memory, (resident_bytes() - rss_before) / static_cast<double>(n));
          engine = static_cast<double>(sim->heap_bytes()) / static_cast<double>(n);
        }
        const Spread s = spread(rates);
        const Spread ratio = spread(round_ratios);
        fmt::print(
            "  {:>8} grains, {} thread{}: {:.4g} per core (min {:.4g}, max {:.4g}), "
            "ratio {:.2f}; per round, to the 5000-grain bed on one thread timed just before: "
            "median {:.2f} (min {:.2f}, max {:.2f}); bytes per grain: {:.0f} held by the "
            "engine, {:.0f} resident; {} steps\n",
            n, t, t > 1 ? "s" : "", s.median, s.min, s.max, s.median / one_thread_rate,
            ratio.median, ratio.min, ratio.max, engine, memory, big_steps);
      }
      // Where the extra time per grain goes, beside the 5000-grain breakdown above.
      breakdown(big, big_box, big_steps, 1);
    }
  }
  if (probe && first_bed.owned > 0)
    probe_cpus(first_bed, bench::BedBox{bench::bed_length, widths.front()}, repeats, "after");
  if (!json_path.empty()) std::ofstream(json_path) << summary.dump(2) << "\n";
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run_benchmark(argc, argv);
  } catch (const std::exception& e) {  // a bed that cannot be read, a full disk
    fmt::print(stderr, "regolith_bed_benchmark: {}\n", e.what());
    return 1;
  }
}
