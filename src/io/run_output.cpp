#include "io/run_output.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/constants.hpp"

#include "io/atomic_file.hpp"
#include "io/scene.hpp"

namespace regolith::io {

void write_grain_csv(const std::filesystem::path& path, const state::ParticleState& s,
                     std::optional<double> time) {
  std::ostringstream out;  // written whole, then renamed into place
  out << grain_csv_header << ",time_s\n";
  const std::string at = time ? fmt::format("{:.17g}", *time) : std::string();
  // In id order, whatever order the engine holds them in (it re-orders them in space), so a
  // file lines up with the scene that made it and with earlier outputs of the run.
  std::vector<std::size_t> rows(s.owned);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  for (const std::size_t i : rows) {
    const Vec3 &x = s.position[i], &v = s.velocity[i], &w = s.angular_velocity[i];
    out << fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}"
        ",{},{},{},{}\n",
        s.id[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, s.radius[i],
        s.mass[i] / (4.0 / 3.0 * pi * s.radius[i] * s.radius[i] * s.radius[i]),
        static_cast<int>(s.fixed[i]), s.material[i], s.tag[i], at);
  }
  write_file_atomically(path, out.str());
}

namespace {

// VTK's appended raw binary: each array's bytes after one "_" at the end of the file, each
// block preceded by its length (header_type UInt64), the arrays pointing at their blocks by
// offset. Exact doubles, a fifth of the ASCII size, and as fast to write as a memcpy.
class AppendedArrays {
 public:
  template <class T>
  std::string array(const char* type, const std::string& name, int components,
                    const std::vector<T>& values) {
    const std::string tag = fmt::format(
        "<DataArray type=\"{}\"{}{} format=\"appended\" offset=\"{}\"/>\n", type,
        name.empty() ? "" : fmt::format(" Name=\"{}\"", name),
        components > 1 ? fmt::format(" NumberOfComponents=\"{}\"", components) : "",
        data_.size());
    const std::uint64_t bytes = values.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    append(values.data(), bytes);
    return tag;
  }
  const std::string& data() const { return data_; }

 private:
  void append(const void* p, std::size_t n) {
    data_.append(static_cast<const char*>(p), n);
  }
  std::string data_;
};

std::vector<double> flat(const std::vector<Vec3>& v, std::size_t n) {
  std::vector<double> out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out[3 * i] = v[i].x;
    out[3 * i + 1] = v[i].y;
    out[3 * i + 2] = v[i].z;
  }
  return out;
}

template <class T>
std::vector<T> first(const std::vector<T>& v, std::size_t n) {
  return std::vector<T>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace

void write_grain_vtp(const std::filesystem::path& path, const state::ParticleState& s,
                     const std::vector<GrainScalar>& extra) {
  static_assert(std::endian::native == std::endian::little, "the .vtp says LittleEndian");
  const std::size_t n = s.owned;
  AppendedArrays blocks;
  std::string out;  // written whole, then renamed into place
  out += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PolyData>\n";
  out += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n);
  out += "      <Points>\n        " + blocks.array("Float64", "", 3, flat(s.position, n)) +
         "      </Points>\n      <PointData Scalars=\"radius_m\">\n";
  auto add = [&](const std::string& tag) { out += "        " + tag; };
  add(blocks.array("Float64", "radius_m", 1, first(s.radius, n)));
  add(blocks.array("Float64", "velocity_m_s", 3, flat(s.velocity, n)));
  add(blocks.array("Float64", "angular_velocity_rad_s", 3, flat(s.angular_velocity, n)));
  add(blocks.array("UInt8", "fixed", 1, first(s.fixed, n)));
  add(blocks.array("UInt16", "material", 1, first(s.material, n)));
  add(blocks.array("UInt64", "id", 1, first(s.id, n)));
  add(blocks.array("UInt8", "tag", 1, first(s.tag, n)));
  for (const auto& a : extra) add(blocks.array("Float64", a.name, 1, first(a.values, n)));
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  out += "      </PointData>\n      <Verts>\n";
  add(blocks.array("Int64", "connectivity", 1, connectivity));
  add(blocks.array("Int64", "offsets", 1, offsets));
  out += "      </Verts>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  out += blocks.data();
  out += "\n  </AppendedData>\n</VTKFile>\n";
  write_file_atomically(path, out);
}

void PvdSeries::write(const std::filesystem::path& path) const {
  std::ostringstream out;  // written whole, then renamed into place
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries_) {
    out << fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", e.time,
                       e.file);
  }
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, out.str());
}

EnergyCsv::EnergyCsv(const std::filesystem::path& path, std::int64_t resume_at)
    : out_(path, resume_at) {
  if (resume_at < 0) out_.append(std::string(energy_csv_header) + "\n");
}

const char* const energy_csv_header =
    "time_s,kinetic_translational_j,kinetic_rotational_j,hertz_j,cohesion_j,"
    "tangential_spring_j,rolling_spring_j,wall_elastic_j,field_potential_j,"
    "dissipated_normal_damping_j,dissipated_tangential_damping_j,dissipated_sliding_j,"
    "dissipated_rolling_j,dissipated_wall_damping_j,dissipated_field_j,dissipated_adhesion_j,"
    "carried_off_j,supplied_j,total_j";

std::string energy_csv_row(const sim::EnergyLedger& e) {
  return fmt::format(
      "{:.9g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},"
      "{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}",
      e.time, e.kinetic_translational, e.kinetic_rotational, e.hertz, e.cohesion,
      e.tangential_spring, e.rolling_spring, e.wall_elastic, e.field_potential,
      e.dissipated_normal_damping, e.dissipated_tangential_damping, e.dissipated_sliding,
      e.dissipated_rolling, e.dissipated_wall_damping, e.dissipated_field, e.dissipated_adhesion,
      e.carried_off, e.supplied, e.total());
}

void EnergyCsv::append(const sim::EnergyLedger& e) { out_.append(energy_csv_row(e) + "\n"); }

ContactCsv::ContactCsv(const std::filesystem::path& path, std::int64_t resume_at)
    : out_(path, resume_at) {
  if (resume_at < 0) {
    out_.append(
        "time_s,grain_contacts,wall_contacts,coordination_number,max_overlap_over_radius,"
        "neighbor_list_builds\n");
  }
}

void ContactCsv::append(double time, const contact::ContactTally& t, std::size_t grains,
                        std::size_t builds) {
  const double z =
      grains ? 2.0 * static_cast<double>(t.contacts) / static_cast<double>(grains) : 0.0;
  out_.append(fmt::format("{:.9g},{},{},{:.6g},{:.6g},{}\n", time, t.contacts, t.wall_contacts, z,
                          t.max_overlap_ratio, builds));
}

}  // namespace regolith::io
