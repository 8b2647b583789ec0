// kind: space_hil — the thesis' §2.4-2.5 teleoperation HIL experiments, end to end in-process.
#include <memory>
#include <string>

#include "control/teleop/earth_side.h"
#include "hil/config/compensation_reader.h"
#include "hil/config/payload_reader.h"
#include "hil/config/teleop_reader.h"
#include "hil/space/rig_backend_factory.h"
#include "hil/space/rig_identity.h"
#include "hil/space/rig_interface.h"
#include "hil/space/rig_tasks.h"
#include "hil/space/space_scenarios.h"
#include "hil/space/teleop_config.h"
#include "hil/space/teleop_tasks.h"

namespace moth::hil {
namespace {

// Everything the tasks refer to, kept alive by Scenario::shared.
struct SpaceHilModels {
  control::PayloadModel payload;
  control::EarthSideModel earth;
  control::OperatorScriptModel script;
  config::TeleopConfig teleop;
  control::DelayCompensationModel compensation;
  std::unique_ptr<RigBackend> rig;  // the tables, the slave arm and its F/T sensor
  TeleopMetricsConfig metrics;
  TeleopChannels channels;
  PayloadChannel payload_channel;
  TableChannel table_channel;
};

}  // namespace

void build_space_hil_scenario(config::Map& root, const config::Document& doc, Scenario& out) {
  auto m = std::make_shared<SpaceHilModels>();
  {
    config::Map payload = root.map("payload");
    m->payload = config::read_payload(payload, doc);
    payload.done();
  }
  // The earth-side prediction model of the payload (eq. 2.8): by default the same mass and
  // inertia (the thesis' "m and I are known"); virtual_payload gives it a modelling error.
  control::PayloadModel virtual_payload = m->payload;
  if (auto v = root.map_if("virtual_payload")) {
    virtual_payload = config::read_payload(*v, doc);
    v->done();
  }
  // The rig with the slave arm (the back-end reads its keys: `tables:`, `slave_rig:` for the
  // simulated one); without `tables:` the simulated tables take the model's defaults.
  RigBackendRequest rig_request;
  rig_request.parts.slave_arm = true;
  rig_request.tables_key_required = false;
  m->rig = make_rig_backend(root, doc, rig_request);
  {
    config::Map c = root.map("compensation");
    config::DelayFileRead delay_file;
    m->compensation = config::read_compensation(c, doc, &delay_file);
    c.done();
    if (m->rig && m->compensation.enabled && delay_file.present) {
      const double period_s = static_cast<double>(out.executive.period_ns) * 1e-9;
      check_delay_record(delay_file.record, delay_file.path, rig_identity(*m->rig, period_s), out);
    }
  }
  {
    config::Map t = root.map("teleop");
    const double period_s = static_cast<double>(out.executive.period_ns) * 1e-9;
    m->teleop = config::read_teleop(t, doc, period_s);
    t.done();
  }
  OperatorSource operator_source = OperatorSource::kScript;
  {
    // source: script (master_force_N, the default) or input (the executive's "operator" input
    // slot, written from outside: then no script is read); dds is that slot fed by moth's DDS
    // subscriber of /moth/operator/wrench (hil/dds/operator_input.h).
    config::Map o = root.map("operator");
    if (o.choice_or("source", "script", {"script", "input", "dds"}) != "script") {
      operator_source = OperatorSource::kInput;
    } else {
      m->script = config::read_operator(o);
    }
    o.done();
  }
  if (auto x = root.map_if("metrics")) {
    m->metrics = read_teleop_metrics(*x);
    x->done();
  }
  if (doc.has_errors()) return;  // the models may be half-read; load_scenario reports it all

  m->earth.arm = m->teleop.virtual_arm;
  m->earth.contact = m->teleop.contact;
  m->earth.payload =
      control::make_virtual_payload_model(virtual_payload.mass_kg, virtual_payload.inertia_B_kgm2);

  // Every pose starts at the origin of the rig frame: the hand holds the grip on the tables at
  // their home, the HIL payload's centre of mass (= the grip) is there, and so are the virtual
  // arm and the virtual payload's grip point.
  const Eigen::Vector3d payload_home_m = Eigen::Vector3d::Zero();
  const control::Pose6 table_home = control::Pose6::Zero();
  TeleopChannels& channels = m->channels;
  out.tasks.push_back(std::make_unique<EarthTask>(m->script, m->earth, channels, operator_source));
  out.tasks.push_back(std::make_unique<UplinkTask>(m->teleop.delay_s, channels));
  out.tasks.push_back(std::make_unique<SlaveLawTask>(m->teleop.slave_law, channels));
  out.tasks.push_back(std::make_unique<HilPayloadTask>(m->payload, channels, m->payload_channel));
  out.tasks.push_back(std::make_unique<TableCommandTask>(m->payload, m->compensation,
                                                         m->payload_channel, m->table_channel,
                                                         payload_home_m, table_home));
  out.tasks.push_back(std::make_unique<RigInterfaceTask>(*m->rig, m->table_channel, table_home,
                                                         slave_arm_ports(channels)));
  out.tasks.push_back(std::make_unique<DownlinkTask>(m->teleop.delay_s, channels));
  out.tasks.push_back(std::make_unique<TeleopMetricsTask>(m->metrics, m->payload.mass_kg, channels,
                                                          m->payload_channel));
  out.shared.push_back(m);
}

}  // namespace moth::hil
