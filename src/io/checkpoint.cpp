#include "io/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/input_file.hpp"

namespace regolith::io {

namespace {

constexpr char magic[8] = {'R', 'E', 'G', 'O', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t format_version = 2;  // 2: grain tags, attachments

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& t) {
    value<std::uint64_t>(t.size());
    bytes_.append(t);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}
  template <class T>
  T value() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> array() {
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - offset_) / sizeof(T)) fail("an array runs past the end of the file");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::string text() {
    const auto n = value<std::uint64_t>();
    if (n > bytes_.size() - offset_) fail("a text runs past the end of the file");
    std::string t(bytes_.data() + offset_, n);
    offset_ += n;
    return t;
  }
  bool done() const { return offset_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("checkpoint {}: {}", source_, what));
  }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - offset_) fail("truncated");
    if (n == 0) return;  // an empty array's data() may be null, which memcpy may not take
    std::memcpy(out, bytes_.data() + offset_, n);
    offset_ += n;
  }
  const std::string& bytes_;
  std::string source_;
  std::size_t offset_ = 0;
};

// Layout fingerprint: a checkpoint from a build whose records differ is refused rather than
// misread.
std::uint64_t layout() {
  return (sizeof(sim::EnergyLedger) << 32) ^ (sizeof(contact::ContactTally) << 16) ^
         (sizeof(neighbor::NeighborList::StoredHistory) << 8) ^ sizeof(contact::ContactHistory);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const sim::Snapshot& s,
                      const Attachments& attachments) {
  Writer w;
  w.value(layout());
  const auto& g = s.grains;
  w.value<std::uint64_t>(g.owned);
  g.for_each_column([&w](const auto& column) { w.array(column); });
  w.value(s.time);
  w.value(s.steps);
  w.value(s.dissipated);
  w.value(s.tally);
  w.value(s.max_overlap_ratio);
  w.value<std::uint8_t>(s.overlap_warned ? 1 : 0);
  w.array(s.histories);
  w.value<std::uint64_t>(attachments.size());
  for (const auto& [name, content] : attachments) {
    w.text(name);
    w.text(content);
  }

  Writer file;
  for (char c : magic) file.value(c);
  file.value(format_version);
  file.value<std::uint64_t>(w.bytes().size());
  file.value(fnv1a(w.bytes()));
  write_file_atomically(path, file.bytes() + w.bytes());
}

Checkpoint read_checkpoint_file(const std::filesystem::path& path) {
  const std::string bytes = read_input_file(path, "checkpoint");
  Reader header(bytes, path.string());
  char m[8];
  for (char& c : m) c = header.value<char>();
  if (std::memcmp(m, magic, sizeof(magic)) != 0) header.fail("not a regolith checkpoint");
  const auto version = header.value<std::uint32_t>();
  if (version != format_version) {
    header.fail(
        fmt::format("format version {}, this build reads version {}", version, format_version));
  }
  const auto size = header.value<std::uint64_t>();
  const auto checksum = header.value<std::uint64_t>();
  const std::size_t header_size = sizeof(magic) + 4 + 8 + 8;
  if (bytes.size() - header_size != size) {
    header.fail(fmt::format("truncated or padded: {} payload bytes, the header says {}",
                            bytes.size() - header_size, size));
  }
  const std::string payload = bytes.substr(header_size);
  if (fnv1a(payload) != checksum) header.fail("checksum mismatch: the file is corrupted");

  Reader r(payload, path.string());
  if (r.value<std::uint64_t>() != layout()) r.fail("written by an incompatible build");
  Checkpoint file;
  sim::Snapshot& s = file.snapshot;
  auto& g = s.grains;
  g.owned = r.value<std::uint64_t>();
  g.for_each_column([&r](auto& column) {
    column = r.array<typename std::decay_t<decltype(column)>::value_type>();
  });
  s.time = r.value<double>();
  s.steps = r.value<std::uint64_t>();
  s.dissipated = r.value<sim::EnergyLedger>();
  s.tally = r.value<contact::ContactTally>();
  s.max_overlap_ratio = r.value<double>();
  s.overlap_warned = r.value<std::uint8_t>() != 0;
  s.histories = r.array<neighbor::NeighborList::StoredHistory>();
  const auto attachment_count = r.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < attachment_count; ++k) {
    std::string name = r.text();
    file.attachments[name] = r.text();
  }
  if (!r.done()) r.fail("unexpected bytes after the last record");
  const std::size_t n = g.id.size();
  bool same = g.owned == n;
  g.for_each_column([n, &same](const auto& column) { same = same && column.size() == n; });
  if (!same) {
    r.fail("inconsistent grain arrays");
  }
  // A file can pass its checksum and still hold what no run could continue from (written by a
  // run that went wrong, or forged): refuse it here, so the caller tries an older one.
  std::vector<std::uint64_t> ids(g.id.begin(), g.id.end());
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) r.fail("two grains share an id");
  auto finite = [](const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(g.position[i]) || !finite(g.velocity[i]) || !finite(g.angular_velocity[i]) ||
        !finite(g.force[i]) || !finite(g.torque[i])) {
      r.fail(fmt::format("grain {} has a non-finite position, velocity, spin or force", g.id[i]));
    }
    if (!(g.radius[i] > 0.0) || !std::isfinite(g.radius[i]) || !(g.mass[i] > 0.0) ||
        !std::isfinite(g.mass[i]) || !std::isfinite(g.inverse_mass[i]) ||
        !std::isfinite(g.inverse_inertia[i]) || g.fixed[i] > 1) {
      r.fail(fmt::format("grain {} has an impossible radius, mass or fixed flag", g.id[i]));
    }
  }
  if (!std::isfinite(s.time) || s.time < 0.0) r.fail("its time is not a finite time >= 0");
  return file;
}

sim::Snapshot read_checkpoint(const std::filesystem::path& path) {
  return read_checkpoint_file(path).snapshot;
}

}  // namespace regolith::io
