#include "hil/dds/qos.h"

#include <stdexcept>
#include <string>

namespace moth::hil::dds {
namespace {

// rmw_cyclonedds reads and writes plain CDR only; without this a writer of a type that XCDR1 can
// express would still offer both, and a reader could pick XCDR2.
void only_xcdr1(dds_qos_t* qos) {
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
}

}  // namespace

dds_qos_t* state_stream_qos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  only_xcdr1(qos);
  return qos;
}

dds_qos_t* status_qos(int32_t history_depth) {
  if (history_depth < 1) {
    throw std::invalid_argument("status_qos: history_depth: expected >= 1, got " +
                                std::to_string(history_depth));
  }
  dds_qos_t* qos = dds_create_qos();
  // 100 ms (Cyclone's default) bounds how long a reliable write may block while readers are
  // behind on acknowledgements; status topics are written rarely, never from the RT cycle.
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, history_depth);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  only_xcdr1(qos);
  return qos;
}

}  // namespace moth::hil::dds
