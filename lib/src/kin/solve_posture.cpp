// kin-solve's posture jobs: body height and attitude <-> the legs' non-rigid joint angles.
#include "rig/kin/posture.hpp"
#include "solve_jobs.hpp"
#include "table_io.hpp"

namespace rig::kin::detail {

int forward_posture(const Model& model, io::CsvReader& reader, io::CsvWriter& writer, const io::Provenance& provenance) {
  const std::size_t iz = need(reader, "z", "--posture (z, roll, pitch)");
  const std::size_t iroll = need(reader, "roll", "--posture (z, roll, pitch)");
  const std::size_t ipitch = need(reader, "pitch", "--posture (z, roll, pitch)");
  time_column(reader);
  std::vector<std::string> produced;
  for (int l = 0; l < leg_count; ++l) {
    produced.push_back(leg_column(l, "theta1"));
    produced.push_back(leg_column(l, "theta2"));
  }
  RowLayout layout(reader, produced);
  writer.comments(reader.take_comments(), provenance);
  writer.header(layout.header());
  while (next_row(reader, writer)) {
    const Posture posture{reader[iz], reader[iroll], reader[ipitch]};
    std::array<LegJoints, leg_count> joints;
    try {
      joints = posture_to_joints(model, posture);
    } catch (const Error& e) {
      // the row's place: a pose out of reach is bad input at this line
      throw Error(e.code(), e.message(), reader.where());
    }
    double* out = layout.begin_row(reader);
    for (const auto& j : joints) {
      *out++ = j.theta1_rad;
      *out++ = j.theta2_rad;
    }
    writer.row(layout.row());
  }
  writer.finish();
  return 0;
}

int inverse_posture(const Model& model, io::CsvReader& reader, io::CsvWriter& writer, const io::Provenance& provenance) {
  std::array<std::size_t, 2 * leg_count> ij{};
  for (int l = 0; l < leg_count; ++l) {
    ij[static_cast<std::size_t>(2 * l)] = need(reader, leg_column(l, "theta1"), "--posture --inverse");
    ij[static_cast<std::size_t>(2 * l + 1)] = need(reader, leg_column(l, "theta2"), "--posture --inverse");
  }
  time_column(reader);
  RowLayout layout(reader, {"z", "roll", "pitch", "residual"});
  writer.comments(reader.take_comments(), provenance);
  writer.header(layout.header());
  std::array<LegJoints, leg_count> joints;
  while (next_row(reader, writer)) {
    for (std::size_t l = 0; l < leg_count; ++l) joints[l] = {reader[ij[2 * l]], reader[ij[2 * l + 1]]};
    double residual = 0;
    const Posture p = joints_to_posture(model, joints, residual);
    double* out = layout.begin_row(reader);
    *out++ = p.z_m;
    *out++ = p.roll_rad;
    *out++ = p.pitch_rad;
    *out = residual;
    writer.row(layout.row());
  }
  writer.finish();
  return 0;
}

} // namespace rig::kin::detail
