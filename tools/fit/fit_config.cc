#include "tools/fit/fit_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "hil/config/reader.h"
#include "tools/fit/rig_parameters.h"

namespace moth::tools::fit {
namespace {

using hil::config::Document;
using hil::config::List;
using hil::config::Map;
using hil::config::Range;

// SCENARIO:METRIC, the scenario one of `scenarios`.
MetricRef read_ref(Map& m, const std::string& key, const std::set<std::string>& scenarios) {
  const auto at = m.where(key);
  const std::string text = m.string(key);
  MetricRef ref;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    if (!text.empty())
      at.error("expected SCENARIO:METRIC (e.g. ff-off:max_force_N), got '" + text + "'");
    return ref;
  }
  ref.scenario = text.substr(0, colon);
  ref.metric = text.substr(colon + 1);
  if (scenarios.count(ref.scenario) == 0) {
    std::string known;
    for (const auto& s : scenarios) known += (known.empty() ? "" : ", ") + s;
    at.error("'" + ref.scenario + "' is not one of the fit's scenarios (" + known + ")");
  }
  return ref;
}

FreeParameter read_parameter(Map& m) {
  FreeParameter p;
  p.name = m.string("name");
  const auto key_at = m.where("key");
  p.key = m.string("key");
  const auto& keys = rig_parameter_keys();
  if (!p.key.empty() && std::find(keys.begin(), keys.end(), p.key) == keys.end()) {
    std::string list;
    for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
    key_at.error("expected one of " + list + ", got '" + p.key + "'");
  }
  if (rig_parameter_is_vector(p.key)) {
    for (double a : m.numbers("axes", 0, Range::closed(0, 5))) {
      if (a != std::floor(a)) m.where("axes").error("expected whole axis numbers 0-5");
      p.axes.push_back(static_cast<int>(a));
    }
    if (m.has("axes") && p.axes.empty()) m.where("axes").error("expected at least one axis (0-5)");
  }
  const std::size_t before = m.error_count();
  p.min = m.number("min");
  p.max = m.number("max");
  p.start = m.number("start");
  p.log_scale = m.choice_or("scale", "linear", {"linear", "log"}) == "log";
  if (m.error_count() == before) {
    if (!(p.min < p.max)) m.where("max").error("expected max > min");
    if (p.start < p.min || p.start > p.max)
      m.where("start").error("expected start within [min, max]");
    if (p.log_scale && p.min <= 0.0) m.where("min").error("expected min > 0 with scale: log");
    if (p.key == "slave_arm.time_constant_s" || p.key.rfind("grip.", 0) == 0 ||
        p.key == "ft_sensor.noise_std") {
      if (p.min < 0.0)
        m.where("min").error("expected a non-negative bound (a physical " + p.key + ")");
    }
  }
  m.done();
  return p;
}

}  // namespace

FitConfig read_fit_config(const std::string& path) {
  Document doc = Document::load(path);
  Map root = doc.root();
  FitConfig c;
  c.file = path;
  c.name = root.string("name");
  c.description = root.string_or("description", "");
  c.base_rig = doc.resolve(root.string("base"));
  c.output = doc.resolve(root.string("output"));

  // Each scenario is known by its file's stem (ff-off for ../scenarios/ff-off.yaml).
  std::set<std::string> scenario_keys;
  List scenarios = root.list("scenarios");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string written = scenarios.string_at(i);
    if (written.empty()) continue;
    const std::string key = std::filesystem::path(written).stem().string();
    if (!scenario_keys.insert(key).second) {
      scenarios.where_at(i).error("a second scenario named '" + key +
                                  "' (scenarios are known by their file's stem)");
      continue;
    }
    c.scenarios.push_back({key, doc.resolve(written)});
  }
  if (scenarios.present() && scenarios.size() == 0)
    root.where("scenarios").error("expected at least one scenario file");

  List params = root.list("parameters");
  for (std::size_t i = 0; i < params.size(); ++i) {
    Map m = params.map_at(i);
    c.parameters.push_back(read_parameter(m));
  }
  if (params.present() && c.parameters.empty())
    root.where("parameters").error("expected at least one free parameter");

  List figures = root.list("figures");
  for (std::size_t i = 0; i < figures.size(); ++i) {
    Map m = figures.map_at(i);
    Figure f;
    f.name = m.string("name");
    f.value = read_ref(m, "value", scenario_keys);
    f.thesis = m.number("thesis");
    if (f.thesis == 0.0 && m.has("thesis"))
      m.where("thesis").error("expected a non-zero figure (the residual is relative to it)");
    f.weight = m.number_or("weight", 1.0, Range::non_negative());
    m.done();
    c.figures.push_back(f);
  }

  if (auto relations = root.list_if("relations")) {
    for (std::size_t i = 0; i < relations->size(); ++i) {
      Map m = relations->map_at(i);
      Relation r;
      r.name = m.string("name");
      r.left = read_ref(m, "left", scenario_keys);
      const std::string op = m.choice("op", {"<=", ">=", "within"});
      r.op = op == "<="   ? RelationOp::kAtMost
             : op == ">=" ? RelationOp::kAtLeast
                          : RelationOp::kWithin;
      // The other side: SCENARIO:METRIC (`right`) or a number (`right_value`).
      if (m.has("right_value")) {
        r.right_is_number = true;
        r.right_number = m.number("right_value");
        if (m.has("right")) m.where("right").error("give right or right_value, not both");
      } else {
        r.right = read_ref(m, "right", scenario_keys);
      }
      if (r.op == RelationOp::kWithin) {
        r.tolerance = m.number("tolerance", Range::positive());
      }
      r.weight = m.number_or("weight", 100.0, Range::non_negative());
      m.done();
      c.relations.push_back(r);
    }
  }

  if (auto search = root.map_if("search")) {
    c.search.max_evaluations = static_cast<std::size_t>(search->integer_or(
        "max_evaluations", static_cast<long>(c.search.max_evaluations), 1, 100000));
    c.search.relative_tolerance =
        search->number_or("relative_tolerance", c.search.relative_tolerance, Range::positive());
    c.search.x_tolerance =
        search->number_or("x_tolerance", c.search.x_tolerance, Range::positive());
    c.search.initial_step =
        search->number_or("initial_step", c.search.initial_step, Range::closed(1e-6, 1.0));
    search->done();
  }
  root.done();
  doc.throw_if_errors();
  return c;
}

}  // namespace moth::tools::fit
