#include "hil/config/tables_reader.h"

#include <optional>
#include <sstream>

#include "hil/config/layered.h"
#include "hil/config/vector_values.h"

namespace moth::hil::config {
namespace {

using Dynamics = plant::ServoResponseModel::Dynamics;

// Where each value that a cross-field check needs was last given (the inline layer wins).
struct ResponseKeys {
  std::optional<Where> dynamics;
  bool bad = false;  // a key of this response was wrong (reported): skip the cross-field check
};
struct LimitKeys {
  std::optional<Where> limits;  // the last min or max given
  bool bad = false;
};
struct TableKeys {
  plant::TableServoModel model;
  ResponseKeys xy_response, hexa_response;
  LimitKeys xy_limits, hexa_limits;
};

const char* dynamics_name(Dynamics d) {
  switch (d) {
    case Dynamics::kFirstOrder:
      return "first_order";
    case Dynamics::kSecondOrder:
      return "second_order";
    case Dynamics::kNone:
      break;
  }
  return "none";
}

void read_response(Map& map, plant::ServoResponseModel& r, ResponseKeys& keys) {
  const std::size_t before = map.error_count();
  r.transport_delay_s =
      map.number_or("transport_delay_s", r.transport_delay_s, Range::closed(0.0, 1.0));
  if (map.has("dynamics")) keys.dynamics = map.where("dynamics");
  const std::string dynamics =
      map.choice_or("dynamics", dynamics_name(r.dynamics), {"none", "first_order", "second_order"});
  r.dynamics = dynamics == "first_order"    ? Dynamics::kFirstOrder
               : dynamics == "second_order" ? Dynamics::kSecondOrder
                                            : Dynamics::kNone;
  r.time_constant_s = map.number_or("time_constant_s", r.time_constant_s, Range::positive());
  r.natural_frequency_hz =
      map.number_or("natural_frequency_hz", r.natural_frequency_hz, Range::positive());
  r.damping_ratio = map.number_or("damping_ratio", r.damping_ratio, Range::positive());
  keys.bad = keys.bad || map.error_count() != before;
}

// The chosen dynamics needs its parameters (given in either layer).
void check_response(const plant::ServoResponseModel& r, const ResponseKeys& keys) {
  if (keys.bad || !keys.dynamics) return;
  if (r.dynamics == Dynamics::kFirstOrder && !(r.time_constant_s > 0.0)) {
    keys.dynamics->error("first_order needs time_constant_s (a positive number)");
  }
  if (r.dynamics == Dynamics::kSecondOrder &&
      !(r.natural_frequency_hz > 0.0 && r.damping_ratio > 0.0)) {
    keys.dynamics->error(
        "second_order needs natural_frequency_hz and damping_ratio (positive numbers)");
  }
}

template <int N>
void read_limits(Map& map, const char* min_key, const char* max_key, const char* speed_key,
                 Eigen::Matrix<double, N, 1>& min, Eigen::Matrix<double, N, 1>& max,
                 Eigen::Matrix<double, N, 1>& speed, LimitKeys& keys) {
  const std::size_t before = map.error_count();
  if (read_vector<N>(map, min_key, min, Range::any())) keys.limits = map.where(min_key);
  if (read_vector<N>(map, max_key, max, Range::any())) keys.limits = map.where(max_key);
  (void)read_vector<N>(map, speed_key, speed, Range::positive());
  keys.bad = keys.bad || map.error_count() != before;
}

// min < max on every axis; for the HEXA the home 0 inside (the X-Y table carries it at home).
template <int N>
void check_limits(const Eigen::Matrix<double, N, 1>& min, const Eigen::Matrix<double, N, 1>& max,
                  bool home_inside, const LimitKeys& keys) {
  if (keys.bad || !keys.limits) return;
  for (int i = 0; i < N; ++i) {
    std::ostringstream out;
    if (!(min(i) < max(i))) {
      out << "axis " << i << ": expected min < max, got [" << min(i) << ", " << max(i) << "]";
    } else if (home_inside && (min(i) > 0.0 || max(i) < 0.0)) {
      out << "axis " << i << ": expected the home 0 inside [" << min(i) << ", " << max(i) << "]";
    }
    if (!out.str().empty()) keys.limits->error(out.str());
  }
}

void read_table_keys(Map& map, const Document&, TableKeys& keys) {
  (void)map.string_or("name", "");
  plant::TableServoModel& m = keys.model;
  if (auto xy = map.map_if("xy_table")) {
    if (auto r = xy->map_if("response")) {
      read_response(*r, m.xy_response, keys.xy_response);
      r->done();
    }
    read_limits<2>(*xy, "min_m", "max_m", "max_speed_mps", m.xy_min_m, m.xy_max_m,
                   m.xy_max_speed_mps, keys.xy_limits);
    xy->done();
  }
  if (auto hexa = map.map_if("hexa_table")) {
    if (auto r = hexa->map_if("response")) {
      read_response(*r, m.hexa_response, keys.hexa_response);
      r->done();
    }
    read_limits<6>(*hexa, "min", "max", "max_speed", m.hexa_min, m.hexa_max, m.hexa_max_speed,
                   keys.hexa_limits);
    hexa->done();
  }
}

}  // namespace

plant::TableServoModel read_tables(Map& map, const Document& doc) {
  TableKeys keys;
  read_layered(map, doc, keys, read_table_keys);
  check_response(keys.model.xy_response, keys.xy_response);
  check_response(keys.model.hexa_response, keys.hexa_response);
  check_limits<2>(keys.model.xy_min_m, keys.model.xy_max_m, false, keys.xy_limits);
  check_limits<6>(keys.model.hexa_min, keys.model.hexa_max, true, keys.hexa_limits);
  return keys.model;
}

}  // namespace moth::hil::config
