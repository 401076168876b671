// Google Benchmark of the bare contact-force kernel on the settled 5000-grain bed's own contact
// list (bench/bare_kernel.hpp), 0.3 m and 0.1 m wide, in two readings: the law alone on columns
// already gathered (contact_kernel), and the contact-force pass that gathers each pair from the
// grains and adds its forces back (contact_pass). Reports time per contact and per step of the
// whole bed; compare with the whole step in regolith_bed_benchmark.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "bare_kernel.hpp"
#include "bed_workload.hpp"

namespace {

using namespace regolith;

// Google Benchmark calls a benchmark several times (to size it, and per repetition): each bed
// is settled once.
const state::ParticleState& bed_of_width(const bench::BedBox& box) {
  static std::map<double, state::ParticleState> beds;
  auto it = beds.find(box.width);
  if (it == beds.end()) {
    const auto csv = std::filesystem::temp_directory_path() / "regolith_kernel_bench_bed.csv";
    it = beds.emplace(box.width, bench::settled_bed(5000, box, csv)).first;
    std::filesystem::remove(csv);
  }
  return it->second;
}

bench::BedBox box_of(const benchmark::State& state) {
  return {bench::bed_length, static_cast<double>(state.range(0)) / 1000.0};
}

void count_per_contact(benchmark::State& state, std::size_t contacts, std::size_t grains) {
  const auto n = static_cast<double>(contacts);
  state.counters["contacts"] = n;
  state.counters["ns_per_contact"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["grain_steps_per_s"] = benchmark::Counter(
      static_cast<double>(grains), benchmark::Counter::kIsIterationInvariantRate);
}

// The law alone, on columns gathered once.
void contact_kernel(benchmark::State& state) {
  const bench::BedBox box = box_of(state);
  const state::ParticleState& bed = bed_of_width(box);
  bench::ContactList contacts = bench::bed_contacts(bed, box);
  const contact::ContactParameters p = bench::bed_contact();
  const bench::BedLaw law{&p, p.normal_damping};
  for (auto _ : state) {
    benchmark::DoNotOptimize(bench::kernel_pass(law, contacts, bench::time_step));
  }
  count_per_contact(state, contacts.contacts, bed.owned);
}

// The contact-force pass: each touching pair gathered from the grains, the law, the forces
// added back onto the grains.
void contact_pass(benchmark::State& state) {
  const bench::BedBox box = box_of(state);
  const state::ParticleState& bed = bed_of_width(box);
  bench::ContactPass pass = bench::bed_contact_pass(bed, box);
  const contact::ContactParameters p = bench::bed_contact();
  const bench::BedLaw law{&p, p.normal_damping};
  for (auto _ : state) {
    benchmark::DoNotOptimize(bench::contact_pass(law, pass, bench::time_step));
  }
  count_per_contact(state, pass.entry.size(), bed.owned);
}

}  // namespace

BENCHMARK(contact_kernel)->Arg(300)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(contact_pass)->Arg(300)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
