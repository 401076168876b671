#include "io/run_identity.hpp"

#include <cstdint>
#include <random>

#include <fmt/format.h>

#include "io/input_file.hpp"

namespace regolith::io {

namespace {

class Fnv1a {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      h_ ^= p[k];
      h_ *= 0x100000001b3ULL;
    }
  }
  template <class T>
  void add(const std::vector<T>& v, std::size_t n) {
    add(v.data(), n * sizeof(T));
  }
  std::string hex() const { return fmt::format("{:016x}", h_); }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace

std::string content_hash(std::string_view bytes) {
  Fnv1a h;
  h.add(bytes.data(), bytes.size());
  return h.hex();
}

std::string bed_hash(const state::ParticleState& g) {
  Fnv1a h;
  const std::size_t n = g.owned;
  h.add(&n, sizeof n);
  h.add(g.id, n);
  h.add(g.position, n);
  h.add(g.velocity, n);
  h.add(g.angular_velocity, n);
  h.add(g.radius, n);
  h.add(g.mass, n);
  h.add(g.fixed, n);
  h.add(g.material, n);
  h.add(g.tag, n);
  return h.hex();
}

std::string new_run_id() {
  std::random_device source;
  const std::uint64_t id = (static_cast<std::uint64_t>(source()) << 32) ^ source();
  return fmt::format("{:016x}", id);
}

std::string scene_identity(const std::filesystem::path& scene_file,
                           const state::ParticleState& bed) {
  return content_hash(read_input_file(scene_file, "scene")) + "-" + bed_hash(bed);
}

}  // namespace regolith::io
