#include "hil/space/space_config.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hil/space/layered_reader.h"

namespace moth::hil {
namespace {

using config::Range;

void read_payload_keys(config::Map& map, const config::Document&, control::PayloadModel& model) {
  (void)map.string_or("name", "");
  model.mass_kg = map.number_or("mass_kg", model.mass_kg, Range::positive());
  if (map.has("inertia_kgm2")) {
    const std::vector<double> v = map.numbers("inertia_kgm2", 0, Range::any());
    if (v.size() == 3) {
      model.inertia_B_kgm2 = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
    } else if (v.size() == 9) {
      model.inertia_B_kgm2 =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
    } else {
      map.where("inertia_kgm2")
          .error("expected 3 numbers (the diagonal) or 9 (the tensor, row-major), got " +
                 std::to_string(v.size()));
    }
  }
}

const char* dynamics_name(plant::ServoResponseModel::Dynamics d) {
  switch (d) {
    case plant::ServoResponseModel::Dynamics::kFirstOrder:
      return "first_order";
    case plant::ServoResponseModel::Dynamics::kSecondOrder:
      return "second_order";
    case plant::ServoResponseModel::Dynamics::kNone:
      break;
  }
  return "none";
}

void read_response(config::Map& map, plant::ServoResponseModel& r) {
  r.transport_delay_s =
      map.number_or("transport_delay_s", r.transport_delay_s, Range::closed(0.0, 1.0));
  const std::string dynamics =
      map.choice_or("dynamics", dynamics_name(r.dynamics), {"none", "first_order", "second_order"});
  r.dynamics = dynamics == "first_order"    ? plant::ServoResponseModel::Dynamics::kFirstOrder
               : dynamics == "second_order" ? plant::ServoResponseModel::Dynamics::kSecondOrder
                                            : plant::ServoResponseModel::Dynamics::kNone;
  r.time_constant_s = map.number_or("time_constant_s", r.time_constant_s, Range::non_negative());
  r.natural_frequency_hz =
      map.number_or("natural_frequency_hz", r.natural_frequency_hz, Range::non_negative());
  r.damping_ratio = map.number_or("damping_ratio", r.damping_ratio, Range::non_negative());
  try {
    plant::validate(r, "response");
  } catch (const std::invalid_argument& e) {
    map.where().error(e.what());
  }
}

template <int N>
void read_vector(config::Map& map, const std::string& key, Eigen::Matrix<double, N, 1>& v,
                 Range range) {
  const std::vector<double> fallback(v.data(), v.data() + N);
  const std::vector<double> read = map.numbers_or(key, fallback, N, range);
  if (read.size() == static_cast<std::size_t>(N)) {
    for (int i = 0; i < N; ++i) v(i) = read[i];
  }
}

void read_table_keys(config::Map& map, const config::Document&, plant::TableServoModel& model) {
  if (auto xy = map.map_if("xy_table")) {
    if (auto r = xy->map_if("response")) {
      read_response(*r, model.xy_response);
      r->done();
    }
    read_vector<2>(*xy, "min_m", model.xy_min_m, Range::any());
    read_vector<2>(*xy, "max_m", model.xy_max_m, Range::any());
    read_vector<2>(*xy, "max_speed_mps", model.xy_max_speed_mps, Range::positive());
    xy->done();
  }
  if (auto hexa = map.map_if("hexa_table")) {
    if (auto r = hexa->map_if("response")) {
      read_response(*r, model.hexa_response);
      r->done();
    }
    read_vector<6>(*hexa, "min", model.hexa_min, Range::any());
    read_vector<6>(*hexa, "max", model.hexa_max, Range::any());
    read_vector<6>(*hexa, "max_speed", model.hexa_max_speed, Range::positive());
    hexa->done();
  }
}

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.12g", v);
  return buffer;
}

}  // namespace

control::PayloadModel read_payload(config::Map& map, const config::Document& doc) {
  control::PayloadModel model;
  read_layered(map, doc, model, read_payload_keys);
  if (!(model.mass_kg > 0.0)) {
    map.where().error("missing required key 'mass_kg' (a positive number), here or in its file");
    return model;
  }
  if (model.inertia_B_kgm2.isZero(0.0)) {
    map.where().error("missing required key 'inertia_kgm2' (3 or 9 numbers), here or in its file");
    return model;
  }
  try {
    control::validate(model);
  } catch (const std::invalid_argument& e) {
    map.where("inertia_kgm2").error(e.what());
  }
  return model;
}

plant::TableServoModel read_tables(config::Map& map, const config::Document& doc) {
  plant::TableServoModel model;
  read_layered(map, doc, model, read_table_keys);
  try {
    plant::validate(model);
  } catch (const std::invalid_argument& e) {
    map.where().error(e.what());
  }
  return model;
}

control::DelayCompensationModel read_compensation(config::Map& map, const config::Document& doc) {
  control::DelayCompensationModel model;
  model.enabled = map.choice("mode", {"off", "predict"}) == "predict";
  const bool has_number = map.has("delay_s");
  const bool has_file = map.has("delay_from");
  if (has_number && has_file) {
    map.where("delay_from").error("give either delay_s or delay_from, not both");
  }
  if (has_file) {
    const TableDelayRecord record = read_table_delay_file(doc.resolve(map.string("delay_from")));
    model.delay_s = record.xy_delay_s;
    model.hexa_delay_s = record.hexa_delay_s;
  }
  if (has_number) model.delay_s = map.number("delay_s", Range::closed(0.0, 1.0));
  if (map.has("hexa_delay_s")) {
    model.hexa_delay_s = map.number("hexa_delay_s", Range::closed(0.0, 1.0));
  }
  model.prediction_step_s =
      map.number_or("prediction_step_s", model.prediction_step_s, Range::closed(1e-5, 0.1));
  if (model.enabled && !has_number && !has_file) {
    map.where().error(
        "mode predict needs the delay: delay_s (seconds) or delay_from (a file "
        "written by the table-delay calibration)");
  }
  return model;
}

TableDelayRecord read_table_delay_file(const std::string& path) {
  config::Document doc = config::Document::load(path);
  config::Map root = doc.root();
  TableDelayRecord record;
  record.xy_delay_s = root.number("xy_delay_s", Range::closed(0.0, 1.0));
  record.hexa_delay_s = root.number("hexa_delay_s", Range::closed(0.0, 1.0));
  record.identified_by = root.string_or("identified_by", "");
  record.xy_fit_percent = root.number_or("xy_fit_percent", 0.0, Range::any());
  record.hexa_fit_percent = root.number_or("hexa_fit_percent", 0.0, Range::any());
  root.done();
  doc.throw_if_errors();
  return record;
}

void write_table_delay_file(const std::string& path, const TableDelayRecord& record) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the identified table delay");
  out << "# Response delay of the tables, identified by the table-delay calibration\n"
      << "# (kind table_calibration; see plant/rig/README.md). Written by the calibration run,\n"
      << "# read by the HIL scenarios through compensation.delay_from. Low-frequency delay:\n"
      << "# transport + lag (s). xy: the X-Y table (x, y); hexa: the HEXA (z, roll, pitch, yaw).\n"
      << "xy_delay_s: " << number_text(record.xy_delay_s) << "\n"
      << "hexa_delay_s: " << number_text(record.hexa_delay_s) << "\n"
      << "identified_by: \"" << record.identified_by << "\"\n"
      << "xy_fit_percent: " << number_text(record.xy_fit_percent) << "\n"
      << "hexa_fit_percent: " << number_text(record.hexa_fit_percent) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace moth::hil
