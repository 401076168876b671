#include "io/run_output.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/constants.hpp"

#include "io/atomic_file.hpp"
#include "io/scene.hpp"

namespace regolith::io {

void write_grain_csv(const std::filesystem::path& path, const sim::ParticleState& s) {
  std::ostringstream out;  // written whole, then renamed into place
  out << grain_csv_header << '\n';
  // In id order, whatever order the engine holds them in (it re-orders them in space), so a
  // file lines up with the scene that made it and with earlier outputs of the run.
  std::vector<std::size_t> rows(s.owned);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  for (const std::size_t i : rows) {
    const Vec3 &x = s.position[i], &v = s.velocity[i], &w = s.angular_velocity[i];
    out << fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}"
        ",{},{},{}\n",
        s.id[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, s.radius[i],
        s.mass[i] / (4.0 / 3.0 * pi * s.radius[i] * s.radius[i] * s.radius[i]),
        static_cast<int>(s.fixed[i]), s.material[i], s.tag[i]);
  }
  write_file_atomically(path, out.str());
}

void write_grain_vtp(const std::filesystem::path& path, const sim::ParticleState& s,
                     const std::vector<GrainScalar>& extra) {
  std::ostringstream out;  // written whole, then renamed into place
  const std::size_t n = s.owned;
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <PolyData>\n";
  out << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n);
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    out << fmt::format("{:.9g} {:.9g} {:.9g}\n", s.position[i].x, s.position[i].y, s.position[i].z);
  }
  out << "        </DataArray>\n      </Points>\n      <PointData Scalars=\"radius_m\">\n";
  auto scalar = [&](const char* name, const char* type, auto value) {
    out << fmt::format("        <DataArray type=\"{}\" Name=\"{}\" format=\"ascii\">\n", type,
                       name);
    for (std::size_t i = 0; i < n; ++i) out << value(i) << '\n';
    out << "        </DataArray>\n";
  };
  auto vector = [&](const char* name, const std::vector<Vec3>& v) {
    out << fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n",
        name);
    for (std::size_t i = 0; i < n; ++i)
      out << fmt::format("{:.9g} {:.9g} {:.9g}\n", v[i].x, v[i].y, v[i].z);
    out << "        </DataArray>\n";
  };
  scalar("radius_m", "Float64", [&](std::size_t i) { return fmt::format("{:.9g}", s.radius[i]); });
  vector("velocity_m_s", s.velocity);
  vector("angular_velocity_rad_s", s.angular_velocity);
  scalar("fixed", "UInt8", [&](std::size_t i) { return std::to_string(s.fixed[i]); });
  scalar("material", "UInt16", [&](std::size_t i) { return std::to_string(s.material[i]); });
  scalar("id", "UInt64", [&](std::size_t i) { return std::to_string(s.id[i]); });
  scalar("tag", "UInt8", [&](std::size_t i) { return std::to_string(s.tag[i]); });
  for (const auto& array : extra) {
    scalar(array.name.c_str(), "Float64",
           [&](std::size_t i) { return fmt::format("{:.9g}", array.values[i]); });
  }
  out << "      </PointData>\n      <Verts>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i << '\n';
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << '\n';
  out << "        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomically(path, out.str());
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
    "dissipated_rolling_j,dissipated_wall_damping_j,dissipated_field_j,carried_off_j,supplied_j,"
    "total_j";

std::string energy_csv_row(const sim::EnergyLedger& e) {
  return fmt::format(
      "{:.9g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},"
      "{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}",
      e.time, e.kinetic_translational, e.kinetic_rotational, e.hertz, e.cohesion,
      e.tangential_spring, e.rolling_spring, e.wall_elastic, e.field_potential,
      e.dissipated_normal_damping, e.dissipated_tangential_damping, e.dissipated_sliding,
      e.dissipated_rolling, e.dissipated_wall_damping, e.dissipated_field, e.carried_off,
      e.supplied, e.total());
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
